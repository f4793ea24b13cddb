#!/usr/bin/env bash
# Lists the command tree of a rodflow binary from its --help texts, one line per command:
#   <command words><TAB><one-line description>
# starting with "rodflow" itself, then every subcommand depth-first ("rodflow bench dem").
# Used by gen-man-pages.sh and gen-bash-completion.sh (and tests/install) so that man pages and
# completion follow the CLI definitions without a second list to keep in sync.
# Usage: cli-tree.sh BIN
set -euo pipefail
bin=$1

# The "Subcommands:" section of `BIN words... --help`: "name<TAB>description" lines.
subcommands() {
  "$bin" "$@" --help | awk '
    /^Subcommands:/ { in_section = 1; next }
    in_section && /^[^ ]/ { in_section = 0 }
    in_section && /^  [a-z][a-z0-9_-]*  / {
      name = $1; sub(/^  [a-z][a-z0-9_-]* +/, ""); print name "\t" $0 }'
}

walk() {
  local line name description
  while IFS=$'\t' read -r name description; do
    [ -n "$name" ] || continue
    printf 'rodflow %s\t%s\n' "$*${*:+ }$name" "$description"
    walk "$@" "$name"
  done < <(subcommands "$@")
}

printf 'rodflow\t%s\n' "$("$bin" --help | head -n 1 | sed 's/^rodflow: //')"
walk
