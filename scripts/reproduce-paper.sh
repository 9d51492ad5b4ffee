#!/usr/bin/env bash
# Reproduces the paper's tables and figures (Omar & Daudeville 2026, Tables 1, 2, 4, 6, 7 and
# Figures 8-11, 15-17, 20) with the paper's own parameters on cdem's packing (with
# --with-calibration it also calibrates the three concretes on this packing: Tables 5 and 6 again),
# and writes docs/paper-reproduction.md with its figures in docs/paper-reproduction/.
#
#   scripts/reproduce-paper.sh [--threads N] [--out DIR] [--fresh] [--with-calibration]
#
# Every study is a `cdem sweep` or `cdem run` into DIR (default out/paper), run with --resume: a
# second call keeps what finished and only redoes what is missing (--fresh: start again). The
# paper's studies take about 23 minutes on 2 cores; --with-calibration adds the three calibrations
# and the seed scatter, about 47 minutes more (README "Reproducing the paper"). The parameters are
# NOT tuned here: the point is to show what the paper's set gives on this packing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

threads=2
out=out/paper
fresh=0
calibrate=0
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads="$2"; shift ;;
    --out) out="$2"; shift ;;
    --fresh) fresh=1 ;;
    --with-calibration) calibrate=1 ;;
    -h|--help) sed -n '2,13s/^# \{0,1\}//p' "$0"; exit 0 ;;
    *) echo "reproduce-paper: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C build cdem >/dev/null
cdem=build/cdem
[ "$fresh" = 1 ] && rm -rf "$out"
mkdir -p "$out"

# study NAME COMMAND...: one study, its outputs in $out/NAME (each test's wall time is in its
# summary.json, which the report adds up).
study() {
  local name=$1; shift
  echo "reproduce-paper: $name ($(date +%H:%M:%S))" >&2
  "$cdem" "$@" -o "$out/$name" --threads "$threads" --resume -q
}

c50=examples/c50_reference.yaml
elastic=(--set test.type=elastic)
base=(--set material.mtl.enabled=false)                      # the base model (Eq. 4 alpha, beta, gamma)
both=(--set "test.type=[compression,tension]")
# Figure 15's preliminary C50 set (section 4.5): T = 4 MPa, C0 = 12 MPa, zeta = 12.
preliminary=(--set material.tension_cutoff=4e6 --set material.cohesion=12e6 --set material.softening=12)

# Tables 1, 2, 4 and Figure 8: elastic tests.
study table1 sweep "$c50" "${elastic[@]}" --vary specimen.tets_per_width=4,5,6,7
study table2 sweep "$c50" "${elastic[@]}" --set specimen.element_size=0.05 \
  --vary "specimen.size=[0.6,0.3,0.3],[0.4,0.4,0.4],[0.25,0.5,0.5],[0.25,0.25,0.25]"
study table4 sweep "$c50" "${elastic[@]}" --vary material.mtl.beta_r=0,1,5,10,50
study fig8 sweep "$c50" "${elastic[@]}" "${base[@]}" --vary material.stiffness_ratio=0,0.2,0.4,0.6,0.8,1
# Table 6 (with the Table 5 parameters) and Figures 17-19: the three concretes.
for concrete in c50_reference r30a7_dry r30a7_wet42; do
  study "table6_$concrete" run "examples/$concrete.yaml"
done
# Table 7 and Figure 20: tension of R30A7 wet at two mean radii (4 and 7 tets per width).
study table7 sweep examples/r30a7_wet42.yaml --set test.type=tension --vary specimen.tets_per_width=4,7
# Figure 9 against 17: compression without the MTL (with it: table6_c50_reference).
study fig9 run "$c50" --set test.type=compression "${base[@]}"
# Figures 10 and 11: the base model's softening and coordination.
study fig10 sweep "$c50" "${both[@]}" "${base[@]}" --vary material.softening=3,13,30
study fig11 sweep "$c50" "${both[@]}" "${base[@]}" --vary specimen.coordination=10,12,14
# Figure 15: beta_r at eta = 5, then eta at beta_r = 5, compression with the preliminary set.
study fig15_beta_r sweep "$c50" --set test.type=compression "${preliminary[@]}" --vary material.mtl.beta_r=1,5,10
study fig15_eta sweep "$c50" --set test.type=compression "${preliminary[@]}" --vary material.mtl.eta=1,5,10
# Figure 16: tension without the MTL (with it: table6_c50_reference).
study fig16 run "$c50" --set test.type=tension "${base[@]}"
# Why nu stays high: the settings that could move it, one at a time (elastic tests).
study nu_coordination sweep "$c50" "${elastic[@]}" --vary specimen.coordination=10,14
study nu_compactness sweep "$c50" "${elastic[@]}" --vary specimen.target_compactness=0.58,0.60,0.63
study nu_mesh sweep "$c50" "${elastic[@]}" --vary specimen.box_mesh=unstructured
if [ "$calibrate" = 1 ]; then
  # Beyond the paper: each concrete calibrated on this packing (cdem calibrate), our Tables 5 and 6.
  for concrete in c50 r30a7_dry r30a7_wet42; do
    study "calibrate_$concrete" calibrate "examples/calibrate_$concrete.yaml"
  done
  # The scatter over packings: the calibrated C50 on five grids whose nodes the seed moves by up to a
  # tenth of a cell (specimen.mesh_jitter; on the exact grid every seed gives the same packing).
  study seeds_c50 sweep "$out/calibrate_c50/calibrated.yaml" --set specimen.mesh_jitter=0.1 --vary specimen.seed=1,2,3,4,5
fi

/usr/bin/python3 scripts/paper_report.py "$out" docs/paper-reproduction.md docs/paper-reproduction
echo "reproduce-paper: -> docs/paper-reproduction.md (figures in docs/paper-reproduction/), runs in $out/" >&2
