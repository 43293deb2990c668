"""All file input and output of parsph: snapshots, gauge tables, run summaries."""
