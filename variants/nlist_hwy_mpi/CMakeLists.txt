# nlist_hwy_mpi: the slab decomposition around nlist_hwy's kernels; baseline code only (the
# kernels are nlist_hwy's objects), MPI reached through variants/common/mpi_world.hpp.
mps_add_variant()
