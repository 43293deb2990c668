"""Everything that knows about ranks: the communicator, the slab decomposition, halo ghosts and
migration.  Physics code never imports this package; serial runs never import mpi4py."""
