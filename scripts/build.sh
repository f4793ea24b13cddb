#!/usr/bin/env bash
# Configures and builds rodflow (Release, -Wall -Wextra) into build/ after installing missing packages.
# Quiet on success; on failure prints the compiler's output.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup-deps.sh"
build="${RODFLOW_BUILD_DIR:-$root/build}"
mkdir -p "$build"
log="$build/build.log"
if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${RODFLOW_CMAKE_ARGS:-} \
       && cmake --build "$build" -j "$(nproc)"; } > "$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "rodflow: build failed (full log: $log)" >&2
  exit 1
fi
grep -E "warning:" "$log" >&2 || true
