#!/usr/bin/env bash
# Set-up + main job: installs what is missing (scripts/install-deps.sh, apt-get), configures and
# builds build/ (Release) and runs the main job, writing under out/.
#
# The main job:
#   - every examples/law_*.yaml through `build/cdem law` into out/law/<name>/ (one line per law);
#   - the paper's reference specimen through `build/cdem pack` into out/pack/;
#   - once the virtual lab exists (`cdem run`) and examples/c50_reference.yaml is there, the
#     reference C50 compression and tension tests: `build/cdem run examples/c50_reference.yaml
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

reference=examples/c50_reference.yaml
if "$cdem" run --help >/dev/null 2>&1 && [ -f "$reference" ]; then
  echo "main-job: reference C50 tests (cdem run $reference -> out/c50_reference/)"
  "$cdem" run "$reference" -o out/c50_reference "$@" || { status=$?; echo "main-job: $reference failed (exit $status)" >&2; }
else
  echo "main-job: virtual lab not available yet (cdem run, $reference): law checks only"
fi
exit "$status"
