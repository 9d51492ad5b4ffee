#!/usr/bin/env bash
# Set-up + main job: installs what is missing (scripts/install-deps.sh, apt-get), configures and
# builds build/ (Release) and runs the main job, writing under out/.
#
# The main job:
#   - every examples/law_*.yaml through `build/cdem law` into out/law/<name>/ (one line per law);
#   - the paper's reference specimen through `build/cdem pack` into out/pack/;
#   - the calibrated C50 on the reference specimen (its parameters from `cdem calibrate
#     examples/calibrate_c50.yaml`): `build/cdem run examples/c50_calibrated.yaml -o out/c50_calibrated`,
#     which prints E, nu, fc, ft, D0.5 against the measured values (within the calibration's
#     tolerances) and writes curves, plots and ParaView files there;
#   - the same tests with the paper's own parameters: `build/cdem run examples/c50_reference.yaml
#     -o out/c50_reference`.
# The command line stays `scripts/main-job.sh`; extra arguments (e.g. --threads 2) are passed to
# every cdem command.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
ninja -C build cdem

cdem=build/cdem
status=0

echo "main-job: interaction laws (cdem law examples/law_*.yaml -> out/law/<name>/law.csv)"
shopt -s nullglob
laws=(examples/law_*.yaml)
[ ${#laws[@]} -gt 0 ] || { echo "main-job: no examples/law_*.yaml" >&2; exit 1; }
for law in "${laws[@]}"; do
  name=$(basename "$law" .yaml)
  printf '%-24s ' "$name"
  "$cdem" law "$law" -o "out/law/$name" "$@" || { status=$?; echo "main-job: $law failed (exit $status)" >&2; }
done

echo "main-job: the paper's reference specimen (cdem pack examples/specimen_c50_box.yaml -> out/pack/)"
"$cdem" pack examples/specimen_c50_box.yaml -o out/pack "$@" || { status=$?; echo "main-job: pack failed (exit $status)" >&2; }

for name in c50_calibrated c50_reference; do
  case=examples/$name.yaml
  what="the calibrated C50"; [ "$name" = c50_reference ] && what="C50 with the paper's parameters"
  echo "main-job: $what (cdem run $case -> out/$name/), 1-2 minutes on 2 cores"
  start=$(date +%s)
  "$cdem" run "$case" -o "out/$name" "$@" || { status=$?; echo "main-job: $case failed (exit $status)" >&2; }
  echo "main-job: $name took $(( $(date +%s) - start )) s; curves, plots and damage.pvd in out/$name/{elastic,compression,tension}/"
done
exit "$status"
