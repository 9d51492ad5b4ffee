#!/usr/bin/env bash
# ctest Mpi.*: `mpirun -n K cdem run` gives the results of one process bit for bit, on compression
# (links break, contacts form) and tension, with any thread count, and a checkpoint written on K
# ranks resumes on another count.
#   mpi_test.sh BUILD_DIR SOURCE_DIR ranks|resume
set -euo pipefail
build="$1" src="$2" what="$3"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
export OMPI_MCA_rmaps_base_oversubscribe=1  # more ranks than cores
export OMP_WAIT_POLICY=passive OMPI_MCA_mpi_yield_when_idle=1  # ranks that wait give their core away
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cdem="$build/cdem"
# Coordination 6 leaves close pairs unlinked: contacts form before the compression stops at 0.2 %.
args=("$src/examples/c50_small.yaml" -q --set specimen.coordination=6 --set specimen.coordination_over=all
      --set test.stop.max_strain=0.002 --set output.vtk_every_strain=5e-4)
check() { /usr/bin/python3 "$src/tests/app/same_run.py" "$tmp/one" "$1"; }

"$cdem" run "${args[@]}" -o "$tmp/one" --threads 1 > /dev/null
contacts=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['compression']['contacts_created'])" "$tmp/one/summary.json")
[ "$contacts" -gt 0 ] || { echo "no contact formed: the test would not cover them"; exit 1; }
case "$what" in
  ranks)
    mpirun -n 1 "$cdem" run "${args[@]}" -o "$tmp/k1" --threads 2 > /dev/null && check "$tmp/k1"
    mpirun -n 2 "$cdem" run "${args[@]}" -o "$tmp/k2" --threads 1 > /dev/null && check "$tmp/k2"
    mpirun -n 3 "$cdem" run "${args[@]}" -o "$tmp/k3" --threads 2 > /dev/null && check "$tmp/k3"
    # A command that runs on one rank says so, and every rank stops with exit 2.
    status=0
    mpirun -n 2 "$cdem" calibrate "$src/examples/calibrate_c50.yaml" -o "$tmp/cal" > "$tmp/cal.log" 2>&1 || status=$?
    [ "$status" = 2 ] && grep -q "runs on one MPI rank" "$tmp/cal.log" || { echo "calibrate on 2 ranks: exit $status"; cat "$tmp/cal.log"; exit 1; }
    ;;
  resume)
    # 2 ranks stop within the compression, 3 resume it; tension starts and stops on 2, 1 finishes.
    mpirun -n 2 "$cdem" run "${args[@]}" -o "$tmp/r" --threads 1 --stop-after-steps 5000 2> /dev/null
    mpirun -n 3 "$cdem" run "${args[@]}" -o "$tmp/r" --threads 1 --resume --stop-after-steps 8000 2> /dev/null
    test -s "$tmp/r/tension/checkpoint.bin" || { echo "the tension test should have stopped with a checkpoint"; exit 1; }
    "$cdem" run "${args[@]}" -o "$tmp/r" --threads 1 --resume > /dev/null 2>&1
    check "$tmp/r"
    ;;
esac
echo "mpi $what: ok"
