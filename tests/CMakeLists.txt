# GoogleTest unit tests, registered with ctest one test case at a time.
include(GoogleTest)
set(test_sources
  test_scene.cpp test_constants.cpp test_particles.cpp test_kernels.cpp test_simulation.cpp
  test_check.cpp test_relocation.cpp test_bench.cpp test_extremes.cpp test_precision.cpp
  test_nlist.cpp test_registry.cpp test_pair_interactions.cpp test_phases.cpp test_slabs.cpp)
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

# The physics validation with fewer experimental points (same bounds), run by nlist_hwy, the
# fp64 variant every CPU runs fastest: it agrees with aos_serial to about 1e-13 (the Check tests
# hold every variant to aos_serial), so the scheme is validated in a quarter of aos_serial's
# time. `mps validate` alone validates aos_serial.
add_test(NAME validate_quick COMMAND mps validate --quick --variant nlist_hwy)
set_tests_properties(validate_quick PROPERTIES ENVIRONMENT "MPS_NO_PROGRESS=1" TIMEOUT 600 COST 1000)
# The ISA isolation tests (isa_isolation_mps_variant_<folder>) come with each variant folder
# (cmake/MpsVariant.cmake).

# The hybrid MPI variant under mpirun (1-4 ranks, oversubscribed): mps check, the 1-rank result
# equal to nlist_hwy's, a dying rank ending the job (tests/mpi_ranks.sh). Where MPI was built.
find_program(MPIRUN_PROGRAM NAMES mpirun mpiexec)
if(MPS_MPI AND MPI_CXX_FOUND AND MPIRUN_PROGRAM)
  add_test(NAME mpi_ranks COMMAND ${CMAKE_SOURCE_DIR}/tests/mpi_ranks.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(mpi_ranks PROPERTIES TIMEOUT 900 COST 500 RUN_SERIAL TRUE)
endif()
