# aos_omp: the textbook AoS kernels under OpenMP; baseline x86-64 code.
mps_add_variant()
