cmake_minimum_required(VERSION 3.25)
project(cdem VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CDEM_WERROR "Treat warnings as errors" OFF)
option(CDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CDEM_TESTS "Build the test suite" ON)
option(CDEM_BENCHMARKS "Build the micro-benchmarks" ON)
option(CDEM_PHYSICS_TESTS "Build the physics suite (minutes of simulation; the sanitizer pass leaves it out)" ON)
option(CDEM_NATIVE "Optimise for this machine's processor (-march=native)" ON)
option(CDEM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only)" OFF)
option(CDEM_MPI "Share run and bench over MPI ranks (Open MPI, libopenmpi-dev); OFF: one process, as before" ON)

find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)   # Gmsh C++ API (libgmsh-dev): the geometry stage
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)   # header-only (libcgal-dev): Delaunay densification of the packing
if(CDEM_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are deprecated)
  find_package(MPI REQUIRED COMPONENTS CXX)  # -DCDEM_MPI=OFF builds without
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CDEM_WERROR)
  add_compile_options(-Werror)
endif()
if(CDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CDEM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native CDEM_HAS_MARCH_NATIVE)
  if(CDEM_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
# Release keeps IEEE semantics (no -ffast-math): results must not depend on the thread count.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# errno is never read: sqrt compiles to one instruction; no code traps floating-point exceptions.
# No contraction of a * b + c by the compiler: the laws fuse where they say so (core/vec3.hpp
# mul_add), so that their eight-at-once instantiation rounds exactly as the scalar one.
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)

# One static library per stage, the folders under src/ (docs/design.md "Data flow"). A stage sees
# only its own headers and those of the stages it builds on: its include folder holds links to
# those folders alone, so an include of a later stage does not compile.
set(CDEM_STAGES core geometry packing io assembly laws solver lab input calibration app)
set(CDEM_USES_core)
if(CDEM_MPI)  # the Communicator of core over MPI: only the app, which starts MPI, sees it
  list(INSERT CDEM_STAGES 1 parallel)
  set(CDEM_USES_parallel core)
endif()
set(CDEM_USES_geometry core)
set(CDEM_USES_packing core geometry)
set(CDEM_USES_io core packing)
set(CDEM_USES_assembly core geometry packing)
set(CDEM_USES_laws core)
set(CDEM_USES_solver core laws)
set(CDEM_USES_lab core geometry packing io assembly laws solver)
set(CDEM_USES_input core geometry laws lab)
set(CDEM_USES_calibration core input io lab laws)
set(CDEM_USES_app core io lab input calibration)
if(CDEM_MPI)
  list(APPEND CDEM_USES_app parallel)
endif()
foreach(stage IN LISTS CDEM_STAGES)
  set(include_dir ${CMAKE_BINARY_DIR}/stage-include/${stage})
  file(MAKE_DIRECTORY ${include_dir})
  set(seen_stages ${CDEM_USES_${stage}} ${stage})
  file(GLOB present RELATIVE ${include_dir} ${include_dir}/*)
  foreach(entry IN LISTS present)  # a link left by an older list, or to another source tree, goes
    set(link ${include_dir}/${entry})
    if(IS_SYMLINK ${link})
      file(READ_SYMLINK ${link} target)
    else()
      set(target "")
    endif()
    if(NOT entry IN_LIST seen_stages OR NOT target STREQUAL "${CMAKE_SOURCE_DIR}/src/${entry}")
      file(REMOVE ${link})
    endif()
  endforeach()
  foreach(seen IN LISTS seen_stages)
    if(NOT EXISTS ${include_dir}/${seen})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${seen} ${include_dir}/${seen} SYMBOLIC)
    endif()
  endforeach()
  file(GLOB stage_sources CONFIGURE_DEPENDS src/${stage}/*.cpp)
  list(FILTER stage_sources EXCLUDE REGEX "src/app/main.cpp$")
  add_library(cdem_${stage} STATIC ${stage_sources})
  target_include_directories(cdem_${stage} PUBLIC ${include_dir})
  foreach(used IN LISTS CDEM_USES_${stage})
    target_link_libraries(cdem_${stage} PUBLIC cdem_${used})
  endforeach()
endforeach()
target_compile_definitions(cdem_core PUBLIC CDEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(cdem_core PUBLIC OpenMP::OpenMP_CXX fmt::fmt Eigen3::Eigen)
target_include_directories(cdem_geometry SYSTEM PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(cdem_geometry PUBLIC ${GMSH_LIBRARY})
target_link_libraries(cdem_packing PRIVATE CGAL::CGAL)  # packing/delaunay.cpp; brings GMP/MPFR and -frounding-math
target_link_libraries(cdem_lab PUBLIC nlohmann_json::nlohmann_json)
target_link_libraries(cdem_input PUBLIC yaml-cpp)
target_link_libraries(cdem_app PUBLIC CLI11::CLI11)
if(CDEM_MPI)
  target_link_libraries(cdem_parallel PUBLIC MPI::MPI_CXX)
endif()
# CDEM_SCRIPTS_DIR: the source tree's scripts (scripts/plot_curve.py draws curve.png), which a program
# run from its build tree uses; an installed one uses its own copy (CDEM_SCRIPTS_RELATIVE below).
target_compile_definitions(cdem_io PRIVATE CDEM_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")
# Every stage: what the tests, the benchmarks and the program link.
add_library(cdem_core_all INTERFACE)
target_link_libraries(cdem_core_all INTERFACE cdem_app)

add_executable(cdem src/app/main.cpp)
target_link_libraries(cdem PRIVATE cdem_app)
if(CDEM_MPI)
  target_compile_definitions(cdem PRIVATE CDEM_WITH_MPI)
endif()
set_target_properties(cdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Install (`cmake --install build --prefix P`): the program in P/bin; the scripts it runs (the plots
# of `run`, `sweep` and `calibrate`) in P/share/cdem/scripts; the examples, the docs and the README
# in P/share/cdem, so that the README's links to docs/ resolve there too.
include(GNUInstallDirs)
set(CDEM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/cdem)
install(TARGETS cdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/plot_curve.py scripts/plot_elastic_fit.py DESTINATION ${CDEM_INSTALL_DATADIR}/scripts)
install(DIRECTORY examples/ DESTINATION ${CDEM_INSTALL_DATADIR}/examples)
install(DIRECTORY docs/ DESTINATION ${CDEM_INSTALL_DATADIR}/docs)
install(FILES README.md DESTINATION ${CDEM_INSTALL_DATADIR})
# The installed program finds its scripts relative to itself (io/plot.hpp find_scripts_dir).
file(RELATIVE_PATH CDEM_SCRIPTS_RELATIVE "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/cdem/scripts")
target_compile_definitions(cdem_io PRIVATE CDEM_SCRIPTS_RELATIVE="${CDEM_SCRIPTS_RELATIVE}")

if(CDEM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE CDEM_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  list(FILTER CDEM_TEST_SOURCES EXCLUDE REGEX "tests/stages/")  # compiled alone (StageBoundaries)
  list(FILTER CDEM_TEST_SOURCES EXCLUDE REGEX "tests/physics/")
  list(FILTER CDEM_TEST_SOURCES EXCLUDE REGEX "tests/fuzz/")  # libFuzzer mains (CDEM_FUZZ)
  add_executable(cdem_tests ${CDEM_TEST_SOURCES})
  target_include_directories(cdem_tests PRIVATE tests)
  target_link_libraries(cdem_tests PRIVATE cdem_core_all GTest::gmock GTest::gtest_main)
  target_compile_definitions(cdem_tests PRIVATE
    CDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CDEM_BINARY="$<TARGET_FILE:cdem>")
  add_dependencies(cdem_tests cdem)
  gtest_discover_tests(cdem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # The tests' own code (checks, small reference solutions) is not what runs long; at -O1 it builds in
  # 113 s instead of 150 s on 2 cores, the program's stages stay at -O3. IEEE semantics either way.
  target_compile_options(cdem_tests PRIVATE $<$<CONFIG:Release>:-O1>)

  add_test(NAME Install.RunsTheExamplesFromAnyFolder
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/app/install_test.sh ${CMAKE_BINARY_DIR})
  # scripts/paper_report.py's estimates of nu on a snapshot with a known field (Debian's Python: vtk9, numpy, matplotlib).
  add_test(NAME PaperReport.PoissonEstimates COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_paper_report.py)
  if(CDEM_MPI)  # mpirun -n 1, 2, 3 against one process, and a checkpoint resumed on other rank counts
    foreach(what ranks resume)
      add_test(NAME Mpi.SameBitsOnAnyRankCount_${what}
               COMMAND bash ${CMAKE_SOURCE_DIR}/tests/app/mpi_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${what})
      # Alone: its ranks meet at every step, so a core taken by another test stalls them all (the
      # ranks test took 116-138 s beside the physics suite, 26 s alone).
      set_tests_properties(Mpi.SameBitsOnAnyRankCount_${what} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
    endforeach()
  endif()

  # The stage boundaries hold: a header of a later stage is out of reach (each probe also compiles
  # where it may, so that a failure means the boundary and nothing else).
  foreach(probe "particles;solver;laws" "case;input;lab")
    list(GET probe 0 file)
    list(GET probe 1 allowed)
    list(GET probe 2 earlier)
    foreach(stage ${allowed} ${earlier})
      add_test(NAME StageBoundaries.${file}_from_${stage}
               COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${CMAKE_BINARY_DIR}/stage-include/${stage}
                       ${CMAKE_SOURCE_DIR}/tests/stages/includes_${file}.cpp)
    endforeach()
    set_tests_properties(StageBoundaries.${file}_from_${earlier} PROPERTIES WILL_FAIL TRUE)
  endforeach()

  # The virtual-lab physics on small specimens (README "Tests"): one process, so that the runs its
  # tests share are done once; two threads (results do not depend on the count). Label `physics`:
  # the sanitizer pass leaves it out (minutes of simulation there).
  if(CDEM_PHYSICS_TESTS)
    file(GLOB CDEM_PHYSICS_SOURCES CONFIGURE_DEPENDS tests/physics/*.cpp)
    add_executable(cdem_physics_tests ${CDEM_PHYSICS_SOURCES})
    target_include_directories(cdem_physics_tests PRIVATE tests)
    target_link_libraries(cdem_physics_tests PRIVATE cdem_core_all GTest::gtest_main)
    target_compile_definitions(cdem_physics_tests PRIVATE CDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # Two processes, so that the calibration (most of the suite: 24-29 runs of the small prism, the
    # count moving with round-off) and the uniaxial tests run side by side; the tests of each share
    # their runs within their process.
    add_test(NAME physics_calibration COMMAND cdem_physics_tests --gtest_filter=Calibration.*)
    add_test(NAME physics COMMAND cdem_physics_tests --gtest_filter=-Calibration.*)
    # COST: started first, also from a clean tree with no timings yet (ctest would otherwise start them
    # last, after the unit tests, and leave the other core idle for their minutes).
    set_tests_properties(physics_calibration PROPERTIES LABELS physics TIMEOUT 1500 ENVIRONMENT "OMP_NUM_THREADS=2"
                         COST 20000)
    set_tests_properties(physics PROPERTIES LABELS physics TIMEOUT 1500 ENVIRONMENT "OMP_NUM_THREADS=2" COST 10000)
  endif()
endif()

if(CDEM_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB CDEM_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  if(CDEM_BENCH_SOURCES)
    add_executable(cdem_microbench ${CDEM_BENCH_SOURCES})
    target_include_directories(cdem_microbench PRIVATE tests)  # the test packings (tests/support)
    target_link_libraries(cdem_microbench PRIVATE cdem_core_all benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()

if(CDEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
