# GoogleTest unit tests, registered with ctest one test case at a time.
include(GoogleTest)
set(test_sources
  test_scene.cpp test_constants.cpp test_particles.cpp test_kernels.cpp test_simulation.cpp
  test_check.cpp test_relocation.cpp test_bench.cpp test_extremes.cpp test_precision.cpp
  test_nlist.cpp)
# The AoSoA relocation tests call aosoa_avx512's kernels: x86-64 code, which only an x86-64
# build with the AVX-512 folders holds (test_nlist.cpp keeps its own such tests under #if).
if(NOT MPS_BUILD_AVX512)
  list(REMOVE_ITEM test_sources test_relocation.cpp)
endif()
add_executable(mps_tests ${test_sources})
target_compile_definitions(mps_tests PRIVATE MPS_AVX512_VARIANTS_BUILT=$<BOOL:${MPS_BUILD_AVX512}>)
target_link_libraries(mps_tests PRIVATE mps_harness GTest::gtest_main)
target_compile_definitions(mps_tests PRIVATE MPS_BINARY="$<TARGET_FILE:mps>")
add_dependencies(mps_tests mps)
gtest_discover_tests(mps_tests DISCOVERY_TIMEOUT 60)

# The physics validation with fewer experimental points (same bounds): about a minute.
add_test(NAME validate_quick COMMAND mps validate --quick)
set_tests_properties(validate_quick PROPERTIES ENVIRONMENT "MPS_NO_PROGRESS=1" TIMEOUT 600 COST 1000)

# Kernel objects must not define weak code for a wider instruction set that a baseline caller
# could be linked to (AVX-512 objects: none at all; Highway objects: none with AVX code).
foreach(variant_target ${variant_targets})
  string(FIND "${variant_target}" "avx512" is_avx512)
  if(NOT is_avx512 EQUAL -1)
    add_test(NAME isa_isolation_${variant_target}
             COMMAND ${CMAKE_SOURCE_DIR}/tests/check_isa_isolation.sh $<TARGET_OBJECTS:${variant_target}>
             COMMAND_EXPAND_LISTS)
  endif()
  string(FIND "${variant_target}" "hwy" is_dispatched)
  if(NOT is_dispatched EQUAL -1)
    add_test(NAME isa_isolation_${variant_target}
             COMMAND ${CMAKE_SOURCE_DIR}/tests/check_isa_isolation.sh --dispatched $<TARGET_OBJECTS:${variant_target}>
             COMMAND_EXPAND_LISTS)
    if(CMAKE_CROSSCOMPILING)  # the objects' own binutils (aarch64-linux-gnu-objdump, ...)
      set_tests_properties(isa_isolation_${variant_target} PROPERTIES ENVIRONMENT "NM=${CMAKE_NM};OBJDUMP=${CMAKE_OBJDUMP}")
    endif()
  endif()
endforeach()
