# soa_avx512_float (variants soa_avx512_fp32 and soa_avx512_mixed): kernel translation
# units get -mavx512f and no FMA contraction, as soa_avx512; the entry and state stay baseline.
set(kernels bucket.cpp relocate.cpp viscosity.cpp update1.cpp collision.cpp pressure.cpp
    pressure_gradient.cpp update2.cpp pressure_output.cpp)
# (gcc 12 warns "may be used uninitialized" inside its own _mm512_reduce_* intrinsics: a false
# positive, silenced here only.)
set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
add_library(mps_variant_soa_avx512_float OBJECT ${kernels} state.cpp variant.cpp)
target_link_libraries(mps_variant_soa_avx512_float PUBLIC mps_core OpenMP::OpenMP_CXX)
