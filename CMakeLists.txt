# Build of the MPS AVX-512 benchmark suite: core physics, one target per variant, harness, tests.
cmake_minimum_required(VERSION 3.25)
project(mps_avx512_suite LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Chosen deliberately: -O3, IEEE arithmetic (no -ffast-math), baseline x86-64 code everywhere
# except the AVX-512 translation units, which carry their own flags. Recorded in results.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy>=1.0)
# Highway targets left out of every Highway translation unit, as "HWY_SSSE3|HWY_AVX3": the
# sanitizer build keeps only what the CPU runs, one target a vector width (Makefile).
set(MPS_HWY_DISABLED_TARGETS "" CACHE STRING "Highway targets not compiled (HWY_X|HWY_Y)")
if(MPS_HWY_DISABLED_TARGETS)
  add_compile_definitions("HWY_DISABLED_TARGETS=(${MPS_HWY_DISABLED_TARGETS})")
endif()
find_library(LIKWID_LIBRARY likwid)
find_path(LIKWID_INCLUDE_DIR likwid-marker.h)

# x86-64 or another processor (aarch64, cross-compiled with cmake/aarch64-linux-gnu.cmake): the
# AVX-512 variants and the tests that call their kernels are x86-64 code, built only there.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(MPS_X86_64 ON)
else()
  set(MPS_X86_64 OFF)
  # IEEE arithmetic as written there too: aarch64's baseline has FMA (x86-64's has not), and
  # GCC would contract a * b + c into it, so the reference would round differently.
  string(APPEND CMAKE_CXX_FLAGS " -ffp-contract=off")
endif()

# MPS_AVX512_VARIANTS=OFF leaves the AVX-512 folders out on x86-64 too: the sanitizer build on a
# CPU without AVX-512 does, since instrumented code outlines std:: templates into weak copies
# compiled for AVX-512 that baseline callers may be linked to (tests/check_isa_isolation.sh
# holds the optimised build to having none).
option(MPS_AVX512_VARIANTS "build the AVX-512 variant folders (x86-64 only)" ON)
if(MPS_X86_64 AND MPS_AVX512_VARIANTS)
  set(MPS_BUILD_AVX512 ON)
else()
  set(MPS_BUILD_AVX512 OFF)
endif()
if(MPS_X86_64)
  set(MPS_NOT_BUILT_REASON "left out of this build (cmake -DMPS_AVX512_VARIANTS=OFF)")
else()
  set(MPS_NOT_BUILT_REASON "x86-64 only (AVX-512 intrinsics), not built for ${CMAKE_SYSTEM_PROCESSOR}")
endif()

string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(MPS_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
string(STRIP "${MPS_CXX_FLAGS}" MPS_CXX_FLAGS)

# Physics contract, scenes, particles, reference helpers.
add_library(mps_core STATIC
  kernels/scene.cpp kernels/params.cpp kernels/particles.cpp kernels/reference.cpp
  kernels/dry_walls.cpp kernels/phase.cpp kernels/parallel_region.cpp)
target_include_directories(mps_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mps_core PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX)

# Variants: every folder with a variant.cpp is one; its CMakeLists.txt calls mps_add_variant()
# with its flags, which also adds the folder's ISA isolation test (hence testing enabled first).
include(cmake/MpsVariant.cmake)
enable_testing()
file(GLOB variant_markers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/variants/*/variant.cpp)
# A folder named for AVX-512 holds x86-64 intrinsics (as tests/CMakeLists.txt reads the name
# too): elsewhere it is not built, and `mps list` names it (MPS_NOT_BUILT_VARIANTS).
set(variant_list "")
set(variant_targets "")
set(MPS_NOT_BUILT_VARIANTS "")
foreach(marker ${variant_markers})
  get_filename_component(dir ${marker} DIRECTORY)
  get_filename_component(variant ${dir} NAME)
  if(NOT MPS_BUILD_AVX512 AND variant MATCHES "avx512")
    list(APPEND MPS_NOT_BUILT_VARIANTS ${variant})
    continue()
  endif()
  add_subdirectory(variants/${variant})
  string(APPEND variant_list "MPS_DECLARE_VARIANT(${variant})\n")
  list(APPEND variant_targets mps_variant_${variant})
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/generated/variant_list.inc.tmp "${variant_list}")
configure_file(${CMAKE_BINARY_DIR}/generated/variant_list.inc.tmp
               ${CMAKE_BINARY_DIR}/generated/variant_list.inc COPYONLY)

# nlist_avx512's state (baseline code) is the Highway list variants' too: built on its own where
# that folder's kernels are not.
if(NOT MPS_BUILD_AVX512 AND "nlist_avx512" IN_LIST MPS_NOT_BUILT_VARIANTS)
  add_library(mps_nlist_state OBJECT variants/nlist_avx512/state.cpp)
  target_link_libraries(mps_nlist_state PUBLIC mps_core OpenMP::OpenMP_CXX)
  list(APPEND variant_targets mps_nlist_state)
endif()
list(JOIN MPS_NOT_BUILT_VARIANTS " " MPS_NOT_BUILT_VARIANTS)
configure_file(harness/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/build_info.hpp @ONLY)

# MPI (Open MPI from Debian) for the hybrid variant; without it, variants/common/mpi_world.cpp is
# one rank and nlist_hwy_mpi reports itself unavailable. The sanitizer and cross builds go
# without (-DMPS_MPI=OFF).
option(MPS_MPI "build the hybrid MPI variant with MPI" ON)
if(MPS_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
add_library(mps_variants STATIC variants/registry.cpp variants/common/mpi_world.cpp)
target_include_directories(mps_variants PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(mps_variants PUBLIC mps_core ${variant_targets})
if(MPS_MPI AND MPI_CXX_FOUND)
  message(STATUS "MPI: ${MPI_CXX_LIBRARY_VERSION_STRING}")
  set_source_files_properties(variants/common/mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS
                              MPS_HAVE_MPI=1)
  target_link_libraries(mps_variants PUBLIC MPI::MPI_CXX)
else()
  message(STATUS "MPI not found or off: nlist_hwy_mpi is built as one rank and unavailable")
endif()

# Harness: timers, the time-step loop, output, validation, the CLI.
add_library(mps_harness STATIC
  harness/kernel_timer.cpp harness/progress.cpp harness/simulation.cpp harness/vtu_writer.cpp
  harness/kernel_check.cpp harness/validate.cpp harness/scene_info.cpp harness/choice.cpp
  harness/check.cpp harness/context.cpp harness/cost_model.cpp harness/plan.cpp
  harness/run_record.cpp harness/bench.cpp harness/sweep.cpp harness/safe_io.cpp)
target_include_directories(mps_harness PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(mps_harness PUBLIC MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(mps_harness PUBLIC mps_variants OpenMP::OpenMP_CXX)
if(LIKWID_LIBRARY AND LIKWID_INCLUDE_DIR)
  message(STATUS "likwid Marker API: ${LIKWID_LIBRARY}")
  target_compile_definitions(mps_harness PUBLIC MPS_HAVE_LIKWID=1)
  target_include_directories(mps_harness PUBLIC ${LIKWID_INCLUDE_DIR})
  target_link_libraries(mps_harness PUBLIC ${LIKWID_LIBRARY})
else()
  message(STATUS "likwid not found: Marker regions compile to nothing")
endif()

# One file per subcommand (harness/commands/), assembled by main.cpp.
add_executable(mps harness/main.cpp harness/commands/common.cpp harness/commands/info.cpp
  harness/commands/run.cpp harness/commands/validate.cpp harness/commands/list.cpp
  harness/commands/check.cpp harness/commands/bench.cpp harness/commands/sweep.cpp)
target_link_libraries(mps PRIVATE mps_harness CLI11::CLI11)

# The gather ceiling of the list kernels: nlist_hwy's own gather, once per Highway target.
add_executable(mps_gather_ceiling harness/gather_ceiling.cpp harness/gather_ceiling_hwy.cpp)
target_link_libraries(mps_gather_ceiling PRIVATE mps_variants)

add_executable(mps_kernels harness/kernel_bench.cpp)
target_link_libraries(mps_kernels PRIVATE mps_harness benchmark::benchmark)
target_compile_definitions(mps_kernels PRIVATE MPS_BINARY_DIR="${CMAKE_BINARY_DIR}")

add_subdirectory(tests)
