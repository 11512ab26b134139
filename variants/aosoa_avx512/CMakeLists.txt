# aosoa_avx512: kernels compiled for AVX-512F, variant.cpp and state.cpp baseline (see
# cmake/MpsVariant.cmake).
mps_add_variant(ISA avx512)
