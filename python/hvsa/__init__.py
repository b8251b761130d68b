"""Hybrid Variational Surface Approximation of triangle meshes.

Segments a triangle mesh into regions, each fitted by a plane, sphere,
cylinder, cone, torus or rolling-ball blend (Wu & Kobbelt 2005), the library
behind the ``hvsa`` command line, on numpy arrays::

    import hvsa
    V, F = hvsa.read_mesh("fandisk.off")        # float64 (n, 3), int32 (m, 3)
    r = hvsa.approximate(V, F, k=24)            # r.labels, r.proxies, r.energy, r.report
    P, _ = hvsa.project(V, F, r)                # vertices moved onto their proxies
    coarse = hvsa.remesh(V, F, r, faces=400)    # coarse.vertices, .faces, .regions, .info
    d = hvsa.distance(V, F, coarse.vertices, coarse.faces)  # d["hausdorff"]["absolute"], ...

``r.proxies`` and ``r.report`` have the form of the CLI's ``proxies.json``
entries and ``report.json``; ``distance`` returns ``hvsa distance``'s JSON.
Errors of the library are ``hvsa.InputError`` (bad data) and
``hvsa.UsageError`` (a bad parameter), both ``hvsa.Error``, a ``ValueError``;
a badly shaped array is a ``ValueError``, a wrong dtype a ``TypeError``.
The long calls release the GIL, so other Python threads run meanwhile.
"""

__version__ = "0.1.0"
__all__ = ["Error", "InputError", "UsageError", "Result", "Remeshed", "read_mesh", "approximate",
           "project", "remesh", "distance", "option_defaults"]

import importlib.util as _util

# The source tree holds no compiled module: there `python3 -m hvsa.batch`
# (standard library only) still works, and the module's names say what is
# missing. A compiled module that fails to load raises as it is.
if _util.find_spec(__name__ + "._hvsa") is None:
    _hvsa = None
else:
    from . import _hvsa

if _hvsa is None:
    def __getattr__(name):
        if name in __all__:
            raise ImportError(f"hvsa.{name} needs the compiled module hvsa._hvsa, which is not next to "
                              f"{__file__}: build the target hvsa_python and import hvsa from "
                              "<build>/python, or install it (cmake --install)")
        raise AttributeError(f"module 'hvsa' has no attribute '{name}'")
else:
    from ._bindings import *  # noqa: F401,F403  (the documented API, python/hvsa/_bindings.py)
