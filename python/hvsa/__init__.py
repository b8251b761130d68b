"""hvsa: hybrid variational surface approximation.

Kept free of imports on the batch branch: `python3 -m hvsa.batch` needs only
the standard library (and Dask for --scheduler), not the compiled module.
"""
