#!/usr/bin/env bash
# The checks of the installed package, one per ctest (tests/install/CMakeLists.txt):
#   prefix      cmake --install the build tree into a fresh $RODFLOW_PREFIX; no source path in the binary
#   dry_run     the installed binary lists the quick campaign's cases from an empty directory, RODFLOW_DATA unset
#   consumer    a separate CMake project: find_package(rodflow), links rodflow::core, runs
#   pkgconfig   pkg-config --cflags --libs rodflow compiles and links the same program
#   man         man rodflow-analyze (MANPATH) prints the analyze options; one page per command
#   completion  the bash completion offers each command's subcommands and options, as --help lists them
# Environment: RODFLOW_BUILD, RODFLOW_PREFIX, RODFLOW_SOURCE, RODFLOW_WORK, CMAKE_COMMAND.
set -euo pipefail
P=$RODFLOW_PREFIX
bin=$P/bin/rodflow
unset RODFLOW_DATA

fail() { echo "FAIL: $*" >&2; exit 1; }

# A fresh empty directory for one check.
workdir() {
  local dir=$RODFLOW_WORK/$1
  rm -rf "$dir" && mkdir -p "$dir" && echo "$dir"
}

# Options of `rodflow words... --help` as the help text prints them (names before the description).
help_options() {
  "$bin" "$@" --help | sed -n '/^Options:/,/^[^ ]/p' | cut -c1-30 | awk '/^  -/ { print $1 }' | tr ',' '\n' | sort
}

check_prefix() {
  rm -rf "$P"
  "$CMAKE_COMMAND" --install "$RODFLOW_BUILD" --prefix "$P" > "$RODFLOW_BUILD/install-test.log"
  for f in bin/rodflow include/rodflow/version.h include/rodflow/geometry/clump_template.h \
           include/minimal_dem/system.h lib/librodflow_common.a lib/libminimal_dem.a \
           lib/cmake/rodflow/rodflowConfig.cmake lib/pkgconfig/rodflow.pc \
           share/rodflow/datasets/campaigns/quick.toml share/man/man1/rodflow.1 \
           share/man/man1/rodflow-analyze.1 share/bash-completion/completions/rodflow; do
    [ -e "$P/$f" ] || fail "not installed: $P/$f"
  done
  if grep -qF "$RODFLOW_SOURCE/datasets" "$bin"; then fail "$bin holds the source path $RODFLOW_SOURCE/datasets"; fi
}

check_dry_run() {
  cd "$(workdir dry_run)"
  local out
  out=$("$bin" reproduce --campaign quick --dry-run) || fail "rodflow reproduce --campaign quick --dry-run failed"
  echo "$out"
  grep -qF "$P/share/rodflow/datasets/campaigns/quick.toml" <<< "$out" || fail "manifest not read from $P/share/rodflow"
  local cases
  cases=$(sed -n 's/^name = "\(.*\)"/\1/p' "$P/share/rodflow/datasets/campaigns/quick.toml")
  [ -n "$cases" ] || fail "no cases in the installed quick.toml"
  # A case is listed by its name, or by its realisations' names <case>.r<k> (replicas).
  for c in $cases; do grep -qE "^ +[0-9]+ ${c//./\\.}(\.r[0-9]+)? " <<< "$out" || fail "case $c not listed"; done
  [ -z "$(ls -A)" ] || fail "the dry run wrote files: $(ls -A)"
}

# Runs a consumer program and checks its line against the installed binary's R = 2 sphere count.
check_consumer_output() {
  local program=$1 spheres got want
  spheres=$("$bin" clump -R 2 --json | sed -n 's/^ *"spheres": \([0-9]*\),*/\1/p')
  want="rodflow $("$bin" --version | awk '{ print $2 }'): R = 2 clump of $spheres spheres"
  got=$("$program") || fail "$program failed"
  [ "$got" = "$want" ] || fail "$program printed '$got', expected '$want'"
  echo "$got"
}

check_consumer() {
  local dir
  dir=$(workdir consumer)
  "$CMAKE_COMMAND" -S "$RODFLOW_SOURCE/tests/install/consumer" -B "$dir" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$P" > "$dir/configure.log" || { cat "$dir/configure.log"; fail "configure"; }
  "$CMAKE_COMMAND" --build "$dir" > "$dir/build.log" || { cat "$dir/build.log"; fail "build"; }
  check_consumer_output "$dir/consumer"
}

check_pkgconfig() {
  local dir flags
  dir=$(workdir pkgconfig)
  flags=$(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs rodflow) || fail "pkg-config rodflow"
  echo "$flags"
  grep -qE -- "-I[^ ]*/include( |$)" <<< "$flags" || fail "no include directory in: $flags"
  grep -qF -- "-lrodflow_common" <<< "$flags" || fail "no -lrodflow_common in: $flags"
  # shellcheck disable=SC2086  # flags are separate words
  c++ -std=c++20 -O0 -o "$dir/consumer" "$RODFLOW_SOURCE/tests/install/consumer/main.cpp" $flags ||
    fail "compiling with the pkg-config flags"
  check_consumer_output "$dir/consumer"
}

check_man() {
  local page
  page=$(MANPATH="$P/share/man" MANWIDTH=100 man rodflow-analyze 2> /dev/null) || fail "man rodflow-analyze"
  for option in $(help_options analyze); do
    grep -qF -- "$option" <<< "$page" || fail "man rodflow-analyze lacks $option"
  done
  man -l "$P/share/man/man1/rodflow-analyze.1" > /dev/null || fail "man -l rodflow-analyze.1"
  local command
  while IFS=$'\t' read -r command _; do
    [ -f "$P/share/man/man1/${command// /-}.1" ] || fail "no man page for $command"
  done < <(bash "$RODFLOW_SOURCE/scripts/cli-tree.sh" "$bin")
  echo "man pages: $(ls "$P/share/man/man1" | wc -l)"
}

# What the completion offers after `rodflow words... <current>`.
complete_words() {
  local current=$1
  shift
  bash -c 'source "$1"; shift; current=$1; shift
           COMP_WORDS=(rodflow "$@" "$current"); COMP_CWORD=$(( $# + 1 )); _rodflow
           printf "%s\n" "${COMPREPLY[@]}"' _ "$P/share/bash-completion/completions/rodflow" "$current" "$@" | sort
}

check_completion() {
  local command words sub want got n=0
  while IFS=$'\t' read -r command _; do
    read -ra words <<< "${command#rodflow}"
    want=$(help_options "${words[@]}")
    got=$(complete_words - "${words[@]}")
    [ "$got" = "$want" ] || fail "completion of '$command -': '$(echo $got)' but --help lists '$(echo $want)'"
    sub=$("$bin" "${words[@]}" --help | sed -n '/^Subcommands:/,/^[^ ]/p' | awk '/^  [a-z]/ { print $1 }' | sort)
    if [ -n "$sub" ]; then
      got=$(complete_words "" "${words[@]}")
      [ "$got" = "$sub" ] || fail "completion of '$command ': '$(echo $got)' but --help lists '$(echo $sub)'"
    fi
    n=$((n + 1))
  done < <(bash "$RODFLOW_SOURCE/scripts/cli-tree.sh" "$bin")
  echo "completion matches --help for $n commands"
}

"check_$1"
