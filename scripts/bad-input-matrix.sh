#!/usr/bin/env bash
# The bad-input matrix: runs the six subcommands that read user files (simulate, import,
# analyze, fit, report, inspect) on each kind of bad input and prints a Markdown table: the exit
# code, the first line of standard error, its number of lines, and whether an existing output
# was lost or anything was left behind beside it. A run that is still going after $TIMEOUT s
# (default 20) is killed and reported as such. The full-disk row needs root (a 2 MB tmpfs).
#   scripts/bad-input-matrix.sh [path/to/rodflow] > matrix.md
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rodflow="${1:-${RODFLOW:-$root/build/tools/rodflow}}"
rodflow="$(realpath "$rodflow" 2>/dev/null || echo "$rodflow")"
timeout_s="${TIMEOUT:-20}"
work="$(mktemp -d /tmp/rodflow-matrix-XXXXXX)"
mounted=""
cleanup() {
  [[ -n "$mounted" ]] && umount -l "$mounted" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
[[ -x "$rodflow" ]] || { echo "no rodflow binary at $rodflow (build it, or pass its path)" >&2; exit 2; }

# ---- good inputs to start from: the shipped clump shear-cell dump, its import, analysis, fit
cd "$work"
dump="$root/datasets/liggghts/cs_clump_R2/dump.cs_clump.txt.gz"
"$rodflow" import liggghts "$dump" -o good.h5 --dt 1e-5 >/dev/null 2>err.txt || { cat err.txt >&2; exit 1; }
"$rodflow" analyze good.h5 -o good.analysis.h5 --strain-kinematic 0 --strain-orientation 0 --window-start 0 >/dev/null 2>&1 ||
  { echo "analyze failed" >&2; exit 1; }
"$rodflow" fit good.analysis.h5 -o good.fit.json --bootstrap 0 --keep-drifting >/dev/null 2>&1 || { echo "fit failed" >&2; exit 1; }
scene_ok='[scene]
kind = "cs"
n_particles = 40
lx = 6.0
ly = 4.0
[run]
settle_time = 0.2
run_time = 0.2
output_interval = 0.1
threads = 1'
csv_ok='# case: matrix
# aspect_ratio: 2
z,gdot,omega_paper,S
1.0,0.412,-0.151,0.55
3.0,0.201,-0.071,0.58
5.0,0.101,-0.031,0.60'
mkdir -p in
: > in/empty.toml; : > in/empty.txt; : > in/empty.h5; : > in/empty.csv; : > in/empty.json
mkdir -p in/directory
head -c 4096 /dev/urandom > in/garbage.bin
head -c 20000 good.h5 > in/truncated.h5
cp good.analysis.h5 in/not_a_trajectory.h5   # HDF5, another schema
cp good.h5 in/not_an_analysis.h5             # HDF5, a trajectory where an analysis is expected
printf '%s\n' "$scene_ok" | sed 's/^n_particles/n_particlse/' > in/misspelled.toml
printf '%s\n' "$scene_ok" | sed 's/^lx = 6.0/lx = "six"/' > in/wrong_type.toml
printf '%s\ndt = -1e-4\n' "$scene_ok" > in/negative_dt.toml
printf '%s\n' "$scene_ok" | sed 's/^lx = 6.0/lx = nan/' > in/nan.toml
printf '%s\n' "$scene_ok" | sed 's/^kind = "cs"/kind = "cylinder"/' > in/unknown_preset.toml
printf '%s\n' "$scene_ok" > in/good.toml
printf '%s\n' "$csv_ok" | sed 's/^z,gdot/z,gdto/' > in/misspelled.csv
printf '%s\n' "$csv_ok" | sed 's/^3.0,0.201/3.0,fast/' > in/wrong_type.csv
printf '%s\n' "$csv_ok" | sed 's/^3.0,0.201/3.0,-0.201/' > in/negative.csv
printf '%s\n' "$csv_ok" | sed 's/^3.0,0.201,-0.071/3.0,0.201,inf/' > in/nan.csv

# ---- the full disk (root only)
full=""
if [[ $(id -u) -eq 0 ]] && mkdir -p disk && mount -t tmpfs -o size=2m tmpfs disk 2>/dev/null; then
  mounted="$work/disk"; full="$work/disk"
  head -c $((2048 * 1024 - 8192)) /dev/zero > disk/filler 2>/dev/null
fi

# One run: cell CMD INPUT-LABEL OUTPUT-PATH-or-'' ARGS... ; prints a table row.
row() {
  local cmd="$1" label="$2" out="$3"
  shift 3
  local outdir="" before="" old=""
  if [[ -n "$out" ]]; then
    outdir="$(dirname "$out")"
    if [[ -w "$outdir" ]] && [[ "$out" != /proc/* ]]; then
      if [[ "$cmd" == report ]]; then mkdir -p "$out" && echo "old report" > "$out/report.md"
      else echo "old output" > "$out" 2>/dev/null; fi
      before="$(ls -A "$outdir" | sort | tr '\n' ' ')"
      old="$(cat "$out" "$out/report.md" 2>/dev/null | md5sum)"
    fi
  fi
  local status
  timeout -s KILL "$timeout_s" "$rodflow" "$@" >/dev/null 2>err.txt
  status=$?
  local first lines note=""
  first="$(head -n 1 err.txt | LC_ALL=C tr -c '[:print:]\n' '?' | cut -c1-140 | sed "s#$work/##g; s#$root/##g; s#|#\\\\|#g")"
  lines="$(wc -l < err.txt)"
  [[ $status -eq 137 ]] && note="killed after ${timeout_s} s (still running); "
  [[ $status -gt 128 && $status -ne 137 ]] && note="crashed (signal $((status - 128))); "
  if [[ -n "$before" ]]; then
    local after now
    after="$(ls -A "$outdir" | sort | tr '\n' ' ')"
    now="$(cat "$out" "$out/report.md" 2>/dev/null | md5sum)"
    if [[ $status -ne 0 ]]; then
      [[ "$now" != "$old" ]] && note+="old output lost; "
      [[ "$after" != "$before" ]] && note+="left: $(comm -13 <(tr ' ' '\n' <<< "$before") <(tr ' ' '\n' <<< "$after") | tr '\n' ' ')"
      [[ -z "$note" ]] && note="old output kept, nothing left"
    else
      note+="output written"
    fi
  fi
  [[ -z "$note" ]] && note="nothing written (no output)"
  printf '| %s | %s | %s | `%s` | %s | %s |\n' "$cmd" "$label" "$status" "$first" "$lines" "$note"
  rm -rf "${out:-/nonexistent}" 2>/dev/null
  [[ -n "$outdir" && -w "$outdir" ]] && find "$outdir" -maxdepth 1 \( -name '*.tmp*' -o -name '.*.tmp*' \) -exec rm -rf {} + 2>/dev/null
  return 0
}

echo "| command | input | exit | first line of stderr | stderr lines | lost / left behind |"
echo "|---|---|---|---|---|---|"
mkdir -p out
# Per command: the file kind it reads, and how its bad variants are given.
for kind in nonexistent empty directory garbage truncated wrong_schema misspelled wrong_type negative_dt nan unknown_preset unwritable full; do
  case $kind in
    nonexistent) sc=in/none.toml dp=in/none.txt tr=in/none.h5 cs=in/none.csv an=in/none.h5 ;;
    empty) sc=in/empty.toml dp=in/empty.txt tr=in/empty.h5 cs=in/empty.csv an=in/empty.h5 ;;
    directory) sc=in/directory dp=in/directory tr=in/directory cs=in/directory an=in/directory ;;
    garbage) sc=in/garbage.bin dp=in/garbage.bin tr=in/garbage.bin cs=in/garbage.bin an=in/garbage.bin ;;
    truncated) sc=in/truncated.h5 dp=in/truncated.h5 tr=in/truncated.h5 cs=in/truncated.h5 an=in/truncated.h5 ;;
    wrong_schema) sc=in/not_a_trajectory.h5 dp=in/not_a_trajectory.h5 tr=in/not_a_trajectory.h5 cs=in/not_an_analysis.h5 an=in/not_an_analysis.h5 ;;
    misspelled|wrong_type|negative_dt|nan|unknown_preset)
      sc=in/$kind.toml dp="$dump" tr=good.h5 an=good.analysis.h5
      case $kind in misspelled) cs=in/misspelled.csv ;; wrong_type) cs=in/wrong_type.csv ;; negative_dt) cs=in/negative.csv ;;
                    nan) cs=in/nan.csv ;; *) cs="" ;; esac ;;
    unwritable|full) sc=in/good.toml dp="$dump" tr=good.h5 cs=in/good.csv an=good.analysis.h5
      printf '%s\n' "$csv_ok" > in/good.csv ;;
  esac
  o=out
  if [[ $kind == unwritable ]]; then o=/proc/rodflow-matrix; fi
  if [[ $kind == full ]]; then
    [[ -z "$full" ]] && { echo "| all | full | - | \`not run: needs root (tmpfs)\` | - | - |"; continue; }
    o="$full"
  fi
  scene_kind=0; [[ $kind == misspelled || $kind == wrong_type || $kind == negative_dt || $kind == nan || $kind == unknown_preset ]] && scene_kind=1
  label="$kind"
  row simulate "$label" "$o/sim.h5" simulate "$sc" -o "$o/sim.h5"
  if [[ $scene_kind == 1 ]]; then
    row import "$label (--scene)" "$o/imp.h5" import liggghts "$dp" --scene "$sc" -o "$o/imp.h5"
    row analyze "$label (--scene)" "$o/a.h5" analyze "$tr" --scene "$sc" -o "$o/a.h5"
    if [[ -n "$cs" ]]; then row fit "$label (csv)" "$o/fit.json" fit "$cs" -o "$o/fit.json" --bootstrap 0; fi
    if [[ $kind == negative_dt ]]; then row import "negative --dt" "$o/imp.h5" import liggghts "$dp" --dt -1e-4 -o "$o/imp.h5"; fi
    if [[ $kind == nan ]]; then row import "--dt nan" "$o/imp.h5" import liggghts "$dp" --dt nan -o "$o/imp.h5"; fi
    continue
  fi
  row import "$label" "$o/imp.h5" import liggghts "$dp" -o "$o/imp.h5" --dt 1e-5
  row analyze "$label" "$o/a.h5" analyze "$tr" -o "$o/a.h5"
  row fit "$label" "$o/fit.json" fit "$cs" -o "$o/fit.json" --bootstrap 0
  if [[ $kind == unwritable || $kind == full ]]; then
    row report "$label" "$o/report" report --fit good.fit.json good.analysis.h5 -o "$o/report"
  else
    row report "$label (case)" "$o/report" report --fit good.fit.json "$an" -o "$o/report"
    row report "$label (--fit)" "$o/report" report --fit "$cs" good.analysis.h5 -o "$o/report"
    row inspect "$label" "" inspect "$tr"
  fi
done
