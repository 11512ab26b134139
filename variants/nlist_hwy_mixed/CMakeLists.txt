# nlist_hwy_mixed: the walks' translation units compiled for every Highway target (as nlist_hwy's,
# whose object library gives the sort, list build, updates and target choice), no FMA
# contraction so lanes round as the scalar code does; the rest baseline.
set(kernels viscosity.cpp collision.cpp pressure.cpp pressure_gradient.cpp)
set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_library(mps_variant_nlist_hwy_mixed OBJECT ${kernels} bucket.cpp relocate.cpp update1.cpp update2.cpp
            pressure_output.cpp variant.cpp)
target_link_libraries(mps_variant_nlist_hwy_mixed PUBLIC mps_variant_nlist_hwy)
