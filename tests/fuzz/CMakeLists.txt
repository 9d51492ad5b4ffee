# libFuzzer harnesses of the input readers (docs/reliability.md "Fuzzing"). They link against a
# small library of the readers and what they call, not the stage libraries: the whole library takes minutes
# to compile on the CI's two cores, these few files well under one.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CDEM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# clang 14 with libstdc++ 12's <experimental/simd> under AVX-512 gives NaN torques in the law blocks
# where GCC gives the right ones (docs/reliability.md "Fuzzing"): scripts/fuzz.sh builds without it.
if(CDEM_NATIVE)
  message(WARNING "CDEM_FUZZ with CDEM_NATIVE: on an AVX-512 machine the solver steps of fuzz_checkpoint go NaN")
endif()

set(CDEM_FUZZ_SANITIZERS address,undefined)
set(CDEM_FUZZ_SOURCES
  src/input/yaml_schema.cpp src/input/material_section.cpp src/input/case_loader.cpp src/input/law_loader.cpp
  src/io/packing_csv.cpp src/io/binary_archive.cpp src/io/atomic_file.cpp src/lab/checkpoint.cpp
  src/solver/simulation.cpp src/solver/integrator.cpp src/solver/interaction_list.cpp src/solver/law_sweep.cpp src/solver/interaction_model.cpp src/laws/cohesive_mtl_lanes.cpp
  src/solver/particles.cpp src/solver/thread_governor.cpp src/solver/time_step.cpp src/laws/interaction.cpp src/laws/stiffness.cpp
  src/solver/domain.cpp src/solver/bisection.cpp src/core/exact_sum.cpp
  src/core/floating_point.cpp src/core/pair_search.cpp src/core/read_file.cpp)
list(TRANSFORM CDEM_FUZZ_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)

# -O1 whatever the build type, and asserts kept: the usual libFuzzer trade between speed and reports.
set(CDEM_FUZZ_FLAGS -O1 -g -UNDEBUG -fno-omit-frame-pointer -fno-sanitize-recover=all
  -Wno-unknown-warning-option)  # core/lanes.hpp silences a GCC-only warning
add_library(cdem_fuzz_readers STATIC ${CDEM_FUZZ_SOURCES})
target_include_directories(cdem_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(cdem_fuzz_readers PUBLIC ${CDEM_FUZZ_FLAGS}
  -fsanitize=fuzzer-no-link,${CDEM_FUZZ_SANITIZERS})
target_link_libraries(cdem_fuzz_readers PUBLIC OpenMP::OpenMP_CXX yaml-cpp fmt::fmt)

foreach(harness fuzz_case fuzz_law fuzz_packing_csv fuzz_checkpoint)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE cdem_fuzz_readers)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer,${CDEM_FUZZ_SANITIZERS})
  set_target_properties(${harness} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
add_custom_target(fuzz DEPENDS fuzz_case fuzz_law fuzz_packing_csv fuzz_checkpoint)
