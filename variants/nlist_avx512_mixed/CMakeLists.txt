# nlist_avx512_mixed: kernel translation units get -mavx512f (the only subset used) and no FMA
# contraction, so lanes round as the scalar code does; the entry stays baseline. The sort, list
# build and updates are nlist_avx512's (its object library).
set(kernels bucket.cpp relocate.cpp viscosity.cpp update1.cpp collision.cpp pressure.cpp
    pressure_gradient.cpp update2.cpp pressure_output.cpp)
set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
add_library(mps_variant_nlist_avx512_mixed OBJECT ${kernels} variant.cpp)
target_link_libraries(mps_variant_nlist_avx512_mixed PUBLIC mps_core OpenMP::OpenMP_CXX)
