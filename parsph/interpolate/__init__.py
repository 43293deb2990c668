"""Interpolation of scattered data (reference section 2): plain numpy arrays in and out."""
