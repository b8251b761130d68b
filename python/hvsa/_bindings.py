"""The API of the package hvsa on top of the compiled module hvsa._hvsa;
hvsa/__init__.py re-exports it (see its docstring)."""

import inspect as _inspect
from typing import NamedTuple as _NamedTuple

import numpy as _np

from . import _hvsa
from ._hvsa import Error, InputError, Result, UsageError, read_mesh

__all__ = ["Error", "InputError", "UsageError", "Result", "Remeshed", "read_mesh", "approximate",
           "project", "remesh", "distance", "option_defaults"]


def option_defaults():
    """approximate()'s keyword arguments and their defaults (the library's), as a dict."""
    return _hvsa.option_defaults()


def approximate(V, F, **options):
    return _hvsa.approximate(V, F, **options)


def _document_approximate():
    # The signature and the list of keywords come from the module's table,
    # so that they show the library's defaults and cannot drift from them.
    defaults, meanings = _hvsa.option_defaults(), _hvsa.option_help()
    parameters = [_inspect.Parameter("V", _inspect.Parameter.POSITIONAL_OR_KEYWORD),
                  _inspect.Parameter("F", _inspect.Parameter.POSITIONAL_OR_KEYWORD)]
    lines = []
    for name, default in defaults.items():
        parameters.append(_inspect.Parameter(name, _inspect.Parameter.KEYWORD_ONLY, default=default))
        lines.append(f"    {name} (default {default!r}): {meanings[name]}")
    approximate.__signature__ = _inspect.Signature(parameters)
    approximate.__doc__ = (
        "Partitions the mesh (V, F) into k regions, each fitted by a proxy.\n\n"
        "V: (n, 3) real numbers; F: (m, 3) integer vertex indices, oriented consistently first\n"
        "where the surface allows it, as read_mesh orients a file's faces (F itself is not\n"
        "changed; labels follow its rows). Returns a Result:\n"
        "    labels  int32 (m,), the region of each face;\n"
        "    proxies one dict per region, as proxies.json's entries (id, type, parameters,\n"
        "            normal_flipped, face_count, area, energy, faces);\n"
        "    energy  the total energy under the metric;\n"
        "    report  report.json's parts that apply (mesh, options, phases, iterations, ...).\n"
        "Same input, options and seed: same result. Keywords (those of `hvsa approximate`):\n"
        + "\n".join(lines)
        + "\nRaises hvsa.InputError (k above the number of faces or below the number of connected\n"
        "components, ...), hvsa.UsageError (an option out of range), TypeError, ValueError.")


_document_approximate()


def project(V, F, r):
    """Vertex projection (paper §4, the CLI's projected.ply): (V2, F2), every vertex moved onto
    the proxy of each region it belongs to, averaged over those regions; F2 equals F.

    r is the Result of approximate() on a mesh with the same faces."""
    return _hvsa.project(V, F, r)


class Remeshed(_NamedTuple):
    """remesh()'s result: vertices float64 (n, 3), faces int32 (m, 3), regions int32 (m,)
    (the region of each coarse triangle) and info (report.json's "remeshed" but its error)."""
    vertices: _np.ndarray
    faces: _np.ndarray
    regions: _np.ndarray
    info: dict


def remesh(V, F, r, **options):
    """Structure-preserving remesh (paper §4, the CLI's remeshed.ply) of (V, F) partitioned by r.

    Keywords (the defaults are the library's, shown in the signature below): faces: 'auto' (16
    per region) or the number of triangles to reach; source: 'input' or 'projected' (decimate
    the projected mesh); placement: 'quadric' or 'proxies'; boundary_factor, boundary_weight,
    fit_rounds, fit_power, variant ('default' or 'paper'): as `hvsa approximate
    --boundary-factor ...`; threads: 0 for every core; progress: None or a callable taking a
    dict (phase, fraction). Returns a Remeshed (vertices, faces, regions, info).
    """
    d = _hvsa.remesh(V, F, r, **options)
    return Remeshed(d["vertices"], d["faces"], d["regions"], d["info"])


def distance(VA, FA, VB, FB, **options):
    """Distances between the surfaces A and B, as `hvsa distance`'s JSON (without the file names):
    {"diagonal", "samples": {"a", "b"}, "hausdorff": {"absolute", "relative"},
     "a_to_b": {"max", "mean", "rms", "max_relative", "rms_relative"}, "b_to_a": {...},
     "rms": {"absolute", "relative"}, "seconds"}; relative values divide by A's bounding-box
    diagonal. samples: points spread over each surface by area, on top of its vertices and edge
    midpoints; same seed, same result (keywords and defaults: the signature below)."""
    return _hvsa.distance(VA, FA, VB, FB, **options)


# The compiled functions' signature lines carry the library's defaults.
remesh.__doc__ += "\n    " + _hvsa.remesh.__doc__.splitlines()[0]
distance.__doc__ += "\n    " + _hvsa.distance.__doc__.splitlines()[0]


