#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole ctest suite.
# When a fuzz build exists (build-fuzz/, see tests/fuzz/README.md), each fuzz target then runs
# for a short fixed budget too: RODFLOW_FUZZ_SECONDS each (default 30; 0 skips), from its seed
# corpus, keeping nothing in the source tree; a finding fails the command and is left in
# $TMPDIR for tests/fuzz/regressions/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "${RODFLOW_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"

fuzz_build="${RODFLOW_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${RODFLOW_FUZZ_SECONDS:-30}"
if [[ -d "$fuzz_build/tests/fuzz" && "$seconds" != 0 ]]; then
  for target in dump scene fit_csv manifest trajectory; do
    binary="$fuzz_build/tests/fuzz/fuzz_$target"
    [[ -x "$binary" ]] || continue
    scratch="$(mktemp -d "${TMPDIR:-/tmp}/rodflow-fuzz-$target-XXXXXX")"
    mkdir -p "$scratch/corpus" "$scratch/tmp"
    echo "fuzz_$target: ${seconds} s"
    TMPDIR="$scratch/tmp" "$binary" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$scratch/" \
      "$scratch/corpus" "$root/tests/fuzz/corpus/$target" 2>"$scratch/log" ||
      { tail -n 40 "$scratch/log"; echo "fuzz_$target: finding kept in $scratch"; exit 1; }
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch/log" || true
    rm -rf "$scratch"
  done
fi
