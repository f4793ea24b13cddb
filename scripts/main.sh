#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job on the
# shipped data (import the shipped LIGGGHTS CS dump into the common schema and print its summary).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
build="${RODFLOW_BUILD_DIR:-$root/build}"
out="$root/reports/main"
mkdir -p "$out"
"$build/tools/rodflow" import liggghts "$root/datasets/liggghts/cs_clump_R2/dump.cs_clump.txt.gz" --dt 2e-5 \
  -o "$out/cs_clump_R2.h5"
"$build/tools/rodflow" inspect "$out/cs_clump_R2.h5"
