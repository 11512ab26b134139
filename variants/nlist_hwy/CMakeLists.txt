# nlist_hwy: Highway kernels compiled for every target Highway offers here; the entry, state,
# target choice, list build, relocate and update1 stay baseline
# (cmake/MpsVariant.cmake).
mps_add_variant(ISA highway BASELINE update1.cpp list_build.cpp relocate.cpp
                SOURCES ${CMAKE_SOURCE_DIR}/variants/common/hwy_targets.cpp)
