#!/usr/bin/env bash
# ctest Install.RunsTheExamplesFromAnyFolder: `cmake --install` into a fresh prefix, then the
# installed program, run from an unrelated folder, drives an example law and a short virtual test
# whose curve.png shows that it found its plot script beside itself.
set -euo pipefail
build_dir="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build_dir" --prefix "$tmp/prefix" > "$tmp/install.log"
# The installed script marks that it ran: the source tree's copy, a fallback, would not.
sed -i "1a import pathlib; pathlib.Path('$tmp/installed_script_ran').touch()" "$tmp/prefix/share/cdem/scripts/plot_curve.py"
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
env -u CDEM_SCRIPTS_DIR "$tmp/prefix/bin/cdem" law "$tmp/prefix/share/cdem/examples/law_contact.yaml" -o law > /dev/null
test -s law/law.csv
env -u CDEM_SCRIPTS_DIR "$tmp/prefix/bin/cdem" run "$tmp/prefix/share/cdem/examples/c50_small.yaml" -o run -q --threads 1 \
  --set material.model=linear_contact --set test.type=compression --set output.curve_every_strain=1e-6 > run.log 2>&1 \
  || { cat run.log; exit 1; }
test -s run/compression/curve.png || { echo "no curve.png: the installed program did not find its plot script"; cat run.log; exit 1; }
grep -q "not written" run.log && { cat run.log; exit 1; }
test -e "$tmp/installed_script_ran" || { echo "the installed program plotted with a script other than its own"; exit 1; }
echo "install: ok"
