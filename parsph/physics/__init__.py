"""Physics of parsph: pure functions and numba loops over particle arrays (no MPI, no I/O)."""
