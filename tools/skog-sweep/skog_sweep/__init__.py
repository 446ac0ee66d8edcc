"""skog-sweep: studies of many skog-sim runs, on one machine, with GNU
parallel, or as a Slurm job array. Manual: docs/skog-sweep.md."""
