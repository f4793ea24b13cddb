#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job on the
# shipped data: the LIGGGHTS dump of the downscaled CS cell (500 R = 2 clumps) is imported into
# the rodflow trajectory schema, summarised, and analysed (profiles, orientation statistics, k).
# The shipped run is a short transient (local strain < 1), so the strain thresholds of the
# steady-state criterion (5 and 10) are switched off for this demonstration.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
rodflow="${RODFLOW_BUILD_DIR:-$root/build}/tools/rodflow"
out="$root/reports/main"
mkdir -p "$out"
"$rodflow" import liggghts "$root/datasets/liggghts/cs_clump_R2/dump.cs_clump.txt.gz" --dt 2e-5 \
  -o "$out/cs_clump_R2.h5"
"$rodflow" inspect "$out/cs_clump_R2.h5"
"$rodflow" analyze "$out/cs_clump_R2.h5" --shear-start 7 --strain-kinematic 0 --strain-orientation 0 \
  -o "$out/cs_clump_R2.analysis.h5" --csv "$out/cs_clump_R2_csv"
echo "profiles: $out/cs_clump_R2_csv/profiles.csv"
cut -d, -f1-12 "$out/cs_clump_R2_csv/profiles.csv" | head -n 6
