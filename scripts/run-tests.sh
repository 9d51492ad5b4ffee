#!/usr/bin/env bash
# Builds and runs the test suite.
#   scripts/run-tests.sh              Release build in build/, warnings as errors, then ctest
#   scripts/run-tests.sh --sanitize   the same in build-asan/ with AddressSanitizer + UBSan
#                                     (-O1 -g1, no MPI; micro-benchmarks and physics suite not built)
# Extra arguments after -- go to ctest (e.g. -- -R Cli). Needs the packages of scripts/install-deps.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

usage() { sed -n '2,6s/^# \{0,1\}//p' "$0"; }
sanitize=0
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize=1 ;;
    -h|--help) usage; exit 0 ;;
    --) shift; ctest_args=("$@"); break ;;
    *) echo "run-tests: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
  shift
done

if [ "$sanitize" = 1 ]; then
  dir=build-asan
  # The physics suite runs minutes of simulation (most of an hour under the sanitizers): the Release
  # pass covers it, and this one does not even build it.
  # Without MPI (Open MPI's own allocations would read as leaks): that is the build without MPI
  # checked, and the ranks of tests/solver/test_domain.cpp are threads, under the sanitizers too.
  # -O1 -g1 (line tables: the reports still name file and line) compiles 2.3x faster than -O2 -g
  # (38 -> 16 s for tests/app/test_run.cpp), and the build is most of this pass.
  config=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DCDEM_SANITIZE=ON
          -DCDEM_BENCHMARKS=OFF -DCDEM_PHYSICS_TESTS=OFF -DCDEM_WERROR=ON -DCDEM_MPI=OFF)
  # Five end-to-end tests repeat whole runs only to compare their numbers (a calibration on 1 and 2
  # threads, a calibration that cannot reach its target, two ensemble calibrations against their members,
  # an elastic test at two rates): minutes of this pass for code the other tests here already run
  # under the sanitizers (the ensemble's timed out at 600 s here). The Release pass runs them.
  ctest_args=(-LE physics
              -E '^(CalibrateCommand\.TheThreadCountDoesNotChangeTheParameters|CalibrateCommand\.AnUnreachablePoissonRatioGivesTheRangeReached|CalibrateCommand\.AnEnsembleFitsTheMeanOverTheSeeds|CalibrateCommand\.AnEnsembleStoppedInItsFirstPhaseNamesTheFirstSeedOnly|RunCommand\.AnElasticTestRunTooFastIsFlagged)$'
              "${ctest_args[@]}")
  # Any error aborts the process with a report (the build already has -fno-sanitize-recover=all).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-abort_on_error=1:halt_on_error=1:print_stacktrace=1}"
else
  dir=build
  config=(-DCMAKE_BUILD_TYPE=Release -DCDEM_SANITIZE=OFF -DCDEM_WERROR=ON)
fi

echo "run-tests: configuring $dir (${config[*]})"
cmake -S . -B "$dir" -G Ninja "${config[@]}" >/dev/null
echo "run-tests: building $dir"
ninja -C "$dir"
# ctest -j2 already keeps both cores busy: one OpenMP thread per test unless the caller says
# otherwise (tests of thread counts set theirs explicitly), and no spinning while waiting.
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
echo "run-tests: testing $dir (OMP_NUM_THREADS=$OMP_NUM_THREADS)"
ctest --test-dir "$dir" --output-on-failure -j2 "${ctest_args[@]}"
