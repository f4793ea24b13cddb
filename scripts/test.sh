#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole ctest suite.
# When a fuzz build exists (build-fuzz/, see tests/fuzz/README.md), each fuzz target built there
# then runs for a short fixed budget too: RODFLOW_FUZZ_SECONDS each (default 30; 0 skips), from
# its seed corpus, with the README's limits, keeping nothing in the source tree. A finding fails
# the command and is left in $TMPDIR for tests/fuzz/regressions/, except fuzz_trajectory_bytes'
# findings inside libhdf5 itself (corrupted HDF5 headers; tests/fuzz/README.md), which are
# reported and kept without failing: rodflow cannot fix them.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "${RODFLOW_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"

fuzz_build="${RODFLOW_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${RODFLOW_FUZZ_SECONDS:-30}"

# True when the first sanitizer stack of log reaches libhdf5 before any rodflow source.
inside_libhdf5() {
  awk 'BEGIN { r = 1 }
       /^ +#[0-9]+ 0x/ { seen = 1; if ($0 ~ /\/src\/rodflow\//) exit; if ($0 ~ /libhdf5/) { r = 0; exit }; next }
       seen && /^$/ { exit }
       END { exit r }' "$1"
}

if [[ -d "$fuzz_build/tests/fuzz" && "$seconds" != 0 ]]; then
  for binary in "$fuzz_build"/tests/fuzz/fuzz_*; do
    target="${binary##*/fuzz_}"
    [[ -x "$binary" && "$target" != regress_* ]] || continue
    case "$target" in
      trajectory_bytes) max_len=131072 ;;  # its seed is a 120 kB HDF5 file
      trajectory_schema) max_len=2048 ;;   # decisions, not bytes: the valid file takes about 110
      *) max_len=4096 ;;
    esac
    scratch="$(mktemp -d "${TMPDIR:-/tmp}/rodflow-fuzz-$target-XXXXXX")"
    mkdir -p "$scratch/corpus" "$scratch/tmp"
    echo "fuzz_$target: ${seconds} s"
    if ! TMPDIR="$scratch/tmp" "$binary" -max_total_time="$seconds" -max_len="$max_len" -malloc_limit_mb=512 \
      -timeout=30 -print_final_stats=1 -artifact_prefix="$scratch/" "$scratch/corpus" "$root/tests/fuzz/corpus/$target" \
      2>"$scratch/log"; then
      tail -n 40 "$scratch/log"
      if [[ "$target" == trajectory_bytes ]] && inside_libhdf5 "$scratch/log"; then
        echo "fuzz_$target: a finding inside libhdf5 (upstream, see tests/fuzz/README.md), kept in $scratch"
        continue
      fi
      echo "fuzz_$target: finding kept in $scratch"
      exit 1
    fi
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch/log" || true
    rm -rf "$scratch"
  done
fi
