# nlist_hwy: Google Highway kernels, each translation unit compiled for every target Highway
# offers here (foreach_target.h: the target attributes are Highway's own, per function), no
# FMA contraction so lanes round as the scalar code does; the entry, state, target choice and
# list helpers stay baseline. AVX3_DL is opted in (HWY_WANT_AVX3_DL).
set(kernels bucket.cpp relocate.cpp viscosity.cpp collision.cpp pressure.cpp pressure_gradient.cpp update2.cpp)
set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_library(mps_variant_nlist_hwy OBJECT ${kernels} update1.cpp pressure_output.cpp list_build.cpp state.cpp
            variant.cpp ${CMAKE_SOURCE_DIR}/variants/common/hwy_targets.cpp)
target_compile_definitions(mps_variant_nlist_hwy PUBLIC HWY_WANT_AVX3_DL)
target_link_libraries(mps_variant_nlist_hwy PUBLIC mps_core OpenMP::OpenMP_CXX PkgConfig::HWY)
