# aos_serial: the reference; plain baseline flags, no OpenMP, no vector ISA beyond x86-64.
add_library(mps_variant_aos_serial OBJECT
  bucket.cpp relocate.cpp viscosity.cpp update1.cpp collision.cpp pressure.cpp pressure_gradient.cpp
  update2.cpp pressure_output.cpp variant.cpp)
target_link_libraries(mps_variant_aos_serial PUBLIC mps_core)
