#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the quick reproduction
# campaign (datasets/campaigns/quick.toml, docs/campaign.md): reduced confined-shear cells for
# R = 1, 2, 3 simulated with minimal_dem, the shipped LIGGGHTS dumps imported, every case
# analysed, one b fitted (paper Eq. 2) and the report written to reports/quick/ (report.md with the
# fit line, the case table, figures, CSV/LaTeX tables, provenance and the campaign's cost table).
# Work files go to runs/quick/; complete trajectories of unchanged scenes are reused on a rerun
# (RODFLOW_RESIMULATE=1 simulates them again). Progress on stderr, the summary on stdout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
rodflow="${RODFLOW_BUILD_DIR:-$root/build}/tools/rodflow"
cd "$root"
extra=()
if [[ "${RODFLOW_RESIMULATE:-0}" == 1 ]]; then extra+=(--resimulate); fi
"$rodflow" reproduce --campaign quick --jobs "$(nproc)" -o reports/quick --work runs/quick "${extra[@]}"
