# cluster_hwy: Highway kernels compiled for every target Highway offers here; the entry, state,
# clusters, bucket, relocate and update2 stay baseline (cmake/MpsVariant.cmake).
mps_add_variant(ISA highway BASELINE bucket.cpp clusters.cpp relocate.cpp update2.cpp
                SOURCES ${CMAKE_SOURCE_DIR}/variants/common/hwy_targets.cpp)
