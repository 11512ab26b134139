# aos_serial: the reference; plain baseline flags, no OpenMP, no vector ISA beyond x86-64.
mps_add_variant(LINK mps_core)
