# nlist_hwy_mixed: the walks compiled for every Highway target; the rest baseline, and the sort,
# list build, updates and target choice are nlist_hwy's (its object library).
mps_add_variant(ISA highway
                BASELINE bucket.cpp update1.cpp update2.cpp
                LINK mps_variant_nlist_hwy)
