"""Run by install_test.cmake: hvsa imports from the directory given, and works."""
import os
import sys

import numpy as np

import hvsa

where = os.path.realpath(sys.argv[1])
for path in (hvsa.__file__, hvsa._hvsa.__file__):
    if not os.path.realpath(path).startswith(where + os.sep):
        sys.exit(f"hvsa imported from {path}, not from {where}")

# A unit square in two triangles: two planar regions, energy 0.
V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
F = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
r = hvsa.approximate(V, F, k=1)
assert r.labels.tolist() == [0, 0] and r.proxies[0]["type"] == "plane", r.proxies
print("hvsa", hvsa.__version__, "from", os.path.dirname(hvsa.__file__))
