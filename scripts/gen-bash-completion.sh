#!/usr/bin/env bash
# Generates the bash completion of rodflow from its --help texts: for every command of the tree
# (cli-tree.sh) its subcommands, its options, and which options take a value (a file name is
# offered after those). Installed as share/bash-completion/completions/rodflow; run by the build
# (cmake/RodflowInstall.cmake), so it follows the CLI definitions; tests/install checks it.
# Usage: gen-bash-completion.sh BIN OUTFILE
set -euo pipefail
bin=$(realpath "$1")
out=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$(dirname "$out")"

# "Options:" section of `BIN words... --help`: one line "<option>[ <TYPE>]" per spelling
# ("-o TEXT", "--output TEXT", "--json").
options_of() {
  "$bin" "$@" --help | awk '
    /^Options:/ { in_section = 1; next }
    in_section && /^[^ ]/ { in_section = 0 }
    in_section && /^  -/ {
      # CLI11 writes the names and type in columns 3-30, the description from column 31 on
      # (or on the next line when they are longer).
      spec = (length($0) > 30) ? substr($0, 1, 30) : $0
      split(spec, field, " "); n = split(field[1], names, ","); type = field[2] ? " " field[2] : ""
      for (i = 1; i <= n; ++i) print names[i] type }'
}

declare -A children
commands=()
while IFS=$'\t' read -r command _; do
  commands+=("$command")
  if [ "$command" != rodflow ]; then
    parent=${command% *}
    children[$parent]+="${children[$parent]:+ }${command##* }"
  fi
done < <(bash "$here/cli-tree.sh" "$bin")

{
  echo "# bash completion for rodflow: generated from the --help texts by scripts/gen-bash-completion.sh."
  echo "declare -gA _rodflow_subcommands=("
  for c in "${commands[@]}"; do
    [ -n "${children[$c]:-}" ] && printf '  [%q]=%q\n' "$c" "${children[$c]}"
  done
  echo ")"
  # Per command: every option, and the options that take a value (a type after the name).
  options_table=$'declare -gA _rodflow_options=(\n' valued_table=$'declare -gA _rodflow_valued=(\n'
  for c in "${commands[@]}"; do
    read -ra words <<< "${c#rodflow}"
    spec=$(options_of "${words[@]}")
    options_table+=$(printf '  [%q]=%q' "$c" "$(cut -d' ' -f1 <<< "$spec" | paste -sd' ')")$'\n'
    valued_table+=$(printf '  [%q]=%q' "$c" "$(awk 'NF > 1 { print $1 }' <<< "$spec" | paste -sd' ')")$'\n'
  done
  printf '%s)\n%s)\n' "$options_table" "$valued_table"
  cat <<'FUNCTION'
_rodflow() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} command=rodflow i word
  for ((i = 1; i < COMP_CWORD; ++i)); do
    word=${COMP_WORDS[i]}
    [[ " ${_rodflow_subcommands[$command]} " == *" $word "* ]] && command="$command $word"
  done
  if [[ $prev == -* && " ${_rodflow_valued[$command]} " == *" $prev "* ]]; then
    COMPREPLY=($(compgen -f -- "$cur"))
  elif [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "${_rodflow_options[$command]}" -- "$cur"))
  elif [[ -n ${_rodflow_subcommands[$command]} ]]; then
    COMPREPLY=($(compgen -W "${_rodflow_subcommands[$command]}" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
  fi
}
complete -o filenames -F _rodflow rodflow
FUNCTION
} > "$out.tmp"
mv "$out.tmp" "$out"
