#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole ctest suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "${RODFLOW_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)" "$@"
