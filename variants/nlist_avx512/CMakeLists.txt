# nlist_avx512: kernel translation units get -mavx512f (the only subset used) and no FMA
# contraction, so lanes round as the scalar code does; the entry and state stay baseline.
set(kernels bucket.cpp relocate.cpp viscosity.cpp update1.cpp collision.cpp pressure.cpp
    pressure_gradient.cpp update2.cpp pressure_output.cpp)
# (gcc 12 warns "may be used uninitialized" inside its own _mm512_reduce_* intrinsics: a false
# positive, silenced here only.)
set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
add_library(mps_variant_nlist_avx512 OBJECT ${kernels} state.cpp variant.cpp)
target_link_libraries(mps_variant_nlist_avx512 PUBLIC mps_core OpenMP::OpenMP_CXX)
