#!/usr/bin/env bash
# Generates the man pages of rodflow from its --help texts with help2man (Debian package help2man):
# rodflow.1 and one page per subcommand, rodflow-<sub>.1 / rodflow-<sub>-<subsub>.1, so that
# `man rodflow-analyze` works after `cmake --install`. Run by the build (cmake/RodflowInstall.cmake).
# Usage: gen-man-pages.sh BIN OUTDIR VERSION
set -euo pipefail
bin=$(realpath "$1")
outdir=$2
version=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$outdir"
rm -f "$outdir"/rodflow*.1
# help2man runs "rodflow <words> --help": put the binary on PATH so that the usage lines read
# "rodflow ...", not the build path.
export PATH="$(dirname "$bin"):$PATH"
tree=$(bash "$here/cli-tree.sh" "$bin")
pages=$(printf '%s\n' "$tree" | cut -f1 | tr ' ' '-' | sed 's/$/(1)/' | paste -sd, | sed 's/,/, /g')
include=$(mktemp)
trap 'rm -f "$include"' EXIT

while IFS=$'\t' read -r command description; do
  page=${command// /-}
  {
    if [ "$command" = rodflow ]; then
      printf '[ENVIRONMENT]\n.TP\n.B RODFLOW_DATA\n'
      printf 'The datasets directory (campaign manifests, shipped dumps). Unset: the installed\n'
      printf '.I <prefix>/share/rodflow/datasets\n'
      printf 'next to the binary (see docs/install.md).\n'
      printf '[FILES]\n.TP\n.I <prefix>/share/rodflow/datasets/campaigns/*.toml\n'
      printf 'The shipped campaign manifests (rodflow reproduce --campaign quick|paper).\n'
      printf '[SEE ALSO]\n%s\n' "${pages#rodflow(1), }"
    else
      printf '[SEE ALSO]\nrodflow(1)\n'
    fi
  } > "$include"
  # shellcheck disable=SC2086  # the command words are separate arguments of the program
  help2man --no-info --version-string="$version" --name="$description" \
           --include="$include" --output="$outdir/$page.1" "$command"
  # help2man titles every page after the program's first word: give each its own title; no
  # hyphenation, so that option names are never split across lines.
  title=$(printf '%s' "$page" | tr '[:lower:]' '[:upper:]')
  sed -i -e "s/^\\.TH RODFLOW /.TH $title /" -e '/^\.TH /a .nh' "$outdir/$page.1"
done <<< "$tree"
