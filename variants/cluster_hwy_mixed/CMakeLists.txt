# cluster_hwy_mixed: the float walks compiled for every Highway target; the rest baseline, and the
# clusters, list, sort, updates and equation of state are cluster_hwy's (its object library).
mps_add_variant(ISA highway BASELINE bucket.cpp relocate.cpp update1.cpp update2.cpp
                LINK mps_variant_cluster_hwy)
