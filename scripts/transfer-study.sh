#!/usr/bin/env bash
# Does a calibrated concrete transfer? Runs a calibrated case (default examples/c50_calibrated.yaml)
# on packings it was not calibrated on and prints the errors against its targets
# (docs/paper-reproduction.md "What transfers"):
#   seeds       the case's tests on seeds 4-7 (the calibration used 1-3): mean, sd, sd/mean;
#   resolution  elastic and tension tests at 5, 6 and 7 tetrahedra per width (the paper's Tables 1, 7);
#   sizes       elastic tests on the paper's Table 2 specimens (element size 0.05 m).
#
#   scripts/transfer-study.sh [CASE.yaml] [--out DIR] [--threads N] [--only seeds|resolution|sizes]
#
# Each study is a `cdem sweep ... --resume` into DIR (default out/transfer): a second call keeps what
# finished. About 20 minutes on 2 cores for the C50 case; the report is DIR/transfer.md.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

case_file=examples/c50_calibrated.yaml
out=out/transfer
threads=2
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    --only) only="$2"; shift ;;
    -h|--help) sed -n '2,12s/^# \{0,1\}//p' "$0"; exit 0 ;;
    -*) echo "transfer-study: unknown option '$1'" >&2; exit 2 ;;
    *) case_file="$1" ;;
  esac
  shift
done
[ -f "$case_file" ] || { echo "transfer-study: $case_file: no such case file" >&2; exit 2; }
cdem=build/cdem
[ -x "$cdem" ] || { echo "transfer-study: build/cdem is missing: run scripts/main-job.sh or ninja -C build cdem" >&2; exit 2; }
mkdir -p "$out"

study() {
  local name=$1; shift
  [ -n "$only" ] && [ "$only" != "$name" ] && return 0
  echo "transfer-study: $name ($(date +%H:%M:%S))" >&2
  "$cdem" sweep "$case_file" -o "$out/$name" --threads "$threads" --resume -q "$@"
}

study seeds --vary specimen.seed=4,5,6,7
study resolution --set "test.type=[elastic, tension]" --vary specimen.tets_per_width=5,6,7
study sizes --set test.type=elastic --set specimen.element_size=0.05 \
  --vary "specimen.size=[0.6,0.3,0.3],[0.4,0.4,0.4],[0.25,0.5,0.5],[0.25,0.25,0.25]"
/usr/bin/python3 scripts/transfer_report.py "$case_file" "$out" | tee "$out/transfer.md"
