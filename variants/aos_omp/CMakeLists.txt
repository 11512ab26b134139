# aos_omp: the textbook AoS kernels under OpenMP; baseline x86-64 code.
add_library(mps_variant_aos_omp OBJECT
  bucket.cpp relocate.cpp viscosity.cpp update1.cpp collision.cpp pressure.cpp
  pressure_gradient.cpp update2.cpp pressure_output.cpp variant.cpp)
target_link_libraries(mps_variant_aos_omp PUBLIC mps_core OpenMP::OpenMP_CXX)
