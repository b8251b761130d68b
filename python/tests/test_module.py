"""Tests of the Python module hvsa (ctest -R python_module).

The CLI round trip needs HVSA_CLI (the hvsa executable) and HVSA_CGAL_MESHES
(CGAL's meshes), which CTest sets; without them those tests are skipped.
"""
import _thread
import inspect
import json
import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import hvsa

CLI = os.environ.get("HVSA_CLI", "")
MESHES = os.environ.get("HVSA_CGAL_MESHES", "")
FANDISK = os.path.join(MESHES, "fandisk.off")
needs_cli = pytest.mark.skipif(not (os.path.isfile(CLI) and os.path.isfile(FANDISK)),
                               reason="HVSA_CLI and HVSA_CGAL_MESHES (fandisk.off) are not set")


# ---------------------------------------------------------------------------
# Generated meshes

def grid(n, normal=(1.0, 2.0, 3.0), size=2.0):
    """An n x n grid of squares, two triangles each, on the plane through the
    origin with this normal."""
    normal = np.asarray(normal, float) / np.linalg.norm(normal)
    u = np.cross(normal, [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    s, t = np.meshgrid(np.linspace(0, size, n + 1), np.linspace(0, size, n + 1), indexing="ij")
    V = s.reshape(-1, 1) * u + t.reshape(-1, 1) * v
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).ravel()
    b, c, d = a + (n + 1), a + (n + 2), a + 1
    F = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int32)
    return V, F


def torus(nu, nv, R=2.0, r=0.7):
    """A closed torus of 2 nu nv triangles, consistently oriented."""
    u = 2 * np.pi * np.arange(nu) / nu
    v = 2 * np.pi * np.arange(nv) / nv
    U, W = np.meshgrid(u, v, indexing="ij")
    V = np.stack([(R + r * np.cos(W)) * np.cos(U), (R + r * np.cos(W)) * np.sin(U), r * np.sin(W)], -1)
    V = V.reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    F = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return V, F.astype(np.int32)


def sphere(rings=24, segments=48, center=(0.5, -1.0, 2.0), radius=1.5):
    """A UV sphere: two poles and rings - 1 circles of `segments` vertices."""
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2 * np.pi * np.arange(segments) / segments
    T, P = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(T) * np.cos(P), np.sin(T) * np.sin(P), np.cos(T)], -1).reshape(-1, 3)
    V = np.concatenate([[[0, 0, 1]], ring, [[0, 0, -1]]]) * radius + center
    south = len(V) - 1
    F = []
    for k in range(segments):
        F.append([0, 1 + k, 1 + (k + 1) % segments])
    for r in range(rings - 2):
        for k in range(segments):
            a, b = 1 + r * segments + k, 1 + r * segments + (k + 1) % segments
            F += [[a, a + segments, b], [b, a + segments, b + segments]]
    last = 1 + (rings - 2) * segments
    for k in range(segments):
        F.append([last + k, south, last + (k + 1) % segments])
    return V, np.array(F, dtype=np.int32)


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(V)} {len(F)} 0\n")
        for p in V:
            f.write(" ".join(repr(float(x)) for x in p) + "\n")
        for t in F:
            f.write("3 " + " ".join(str(int(i)) for i in t) + "\n")


def face_areas(V, F):
    V = np.asarray(V, float)
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], check=True, capture_output=True, text=True)


@pytest.fixture(scope="module")
def fandisk():
    if not os.path.isfile(FANDISK):
        pytest.skip("HVSA_CGAL_MESHES (fandisk.off) is not set")
    return hvsa.read_mesh(FANDISK)


@pytest.fixture(scope="module")
def fandisk_result(fandisk):
    V, F = fandisk
    return hvsa.approximate(V, F, k=24)


# ---------------------------------------------------------------------------
# The round trip against the CLI: same mesh, same options, same outputs.

ROUND_TRIPS = {
    "defaults": ([], {}),
    "tuned": (["--metric", "l2", "--seeding", "random", "--seed", "7", "--max-iters", "40", "--tol", "1e-3",
               "--teleports", "3", "--teleport-batch", "2", "--relaxations", "1", "--patience", "3",
               "--teleport-iters", "3", "--hybrid-tol", "1e-5", "--hybrid-patience", "4",
               "--hybrid-teleport-iters", "5", "--curvature-rings", "3", "--type-margin", "0.2",
               "--max-radius-ratio", "40", "--max-axis-spread", "0.3",
               "--primitives", "plane,sphere,cylinder,cone,torus,blend", "--threads", "1"],
              dict(metric="l2", seeding="random", seed=7, max_iterations=40, tolerance=1e-3, teleports=3,
                   teleport_batch=2, relaxations=1, patience=3, teleport_iterations=3, hybrid_tolerance=1e-5,
                   hybrid_patience=4, hybrid_teleport_iterations=5, curvature_rings=3, type_margin=0.2,
                   max_radius_ratio=40, max_axis_spread=0.3,
                   primitives=["plane", "sphere", "cylinder", "cone", "torus", "blend"], threads=1)),
}


@needs_cli
@pytest.mark.parametrize("name", ROUND_TRIPS)
def test_round_trip_with_cli(name, fandisk, tmp_path):
    flags, keywords = ROUND_TRIPS[name]
    cli("approximate", FANDISK, "-k", 24, "-o", tmp_path, "--error-samples", 0, "--quiet", *flags)
    V, F = fandisk
    r = hvsa.approximate(V, F, k=24, **keywords)

    labels = np.loadtxt(tmp_path / "labels.txt", dtype=np.int64)
    assert r.labels.dtype == np.int32 and r.labels.shape == (len(F),)
    assert np.array_equal(r.labels, labels)

    proxies = json.loads((tmp_path / "proxies.json").read_text())
    assert len(r.proxies) == 24
    assert r.proxies == proxies["proxies"]  # exactly: the same doubles
    assert r.energy == proxies["energy"]

    report = json.loads((tmp_path / "report.json").read_text())
    assert r.report["energy"] == report["energy"] == r.energy
    assert r.report["partition_energy"] == report["partition_energy"] == r.partition_energy
    for key, value in r.report.items():
        if key == "seconds":
            assert set(value) < set(report["seconds"]) and value["threads"] == report["seconds"]["threads"]
        elif key == "phases":  # the same but their seconds
            assert [dict(p, seconds=0) for p in value] == [dict(p, seconds=0) for p in report[key]]
        elif key == "mesh":
            assert value == {k: report["mesh"][k] for k in value}
            assert set(value) == {"vertices", "triangles", "input_faces", "components"}
        else:
            assert value == report[key], key
    # Everything report.json has of the partition is there (the rest is the
    # CLI's command line, its projected and remeshed meshes and primitives.step).
    assert set(report) - set(r.report) == {"command", "projected", "remeshed", "step"}


@needs_cli
def test_distance_matches_cli(tmp_path):
    VA, FA = grid(6)
    VB, FB = torus(12, 8)
    write_off(tmp_path / "a.off", VA, FA)
    write_off(tmp_path / "b.off", VB, FB)
    expected = json.loads(cli("distance", tmp_path / "a.off", tmp_path / "b.off", "--samples", 5000,
                              "--seed", 3, "--quiet").stdout)
    # The OFF text holds every double exactly (repr), so both measure the same meshes.
    got = hvsa.distance(VA, FA, VB, FB, samples=5000, seed=3)
    assert list(got) == [k for k in expected if k not in ("a", "b")]
    del expected["a"], expected["b"], expected["seconds"], got["seconds"]
    assert got == expected


# ---------------------------------------------------------------------------
# read_mesh

CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def write_cube(path):
    """The unit cube in the format of the path's extension, quads where the format has polygons."""
    ext = os.path.splitext(path)[1]
    with open(path, "w") as f:
        if ext == ".off":
            f.write("OFF\n8 6 0\n" + "".join("%d %d %d\n" % v for v in CUBE_V))
            f.write("".join("4 %d %d %d %d\n" % q for q in CUBE_QUADS))
        elif ext == ".obj":
            f.write("".join("v %d %d %d\n" % v for v in CUBE_V))
            f.write("".join("f %d %d %d %d\n" % tuple(i + 1 for i in q) for q in CUBE_QUADS))
        elif ext == ".ply":
            f.write("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n")
            f.write("".join("%d %d %d\n" % v for v in CUBE_V))
            f.write("".join("4 %d %d %d %d\n" % q for q in CUBE_QUADS))
        elif ext == ".stl":
            f.write("solid cube\n")
            for q in CUBE_QUADS:
                for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
                    f.write(" facet normal 0 0 0\n  outer loop\n")
                    f.write("".join("   vertex %d %d %d\n" % CUBE_V[i] for i in t))
                    f.write("  endloop\n endfacet\n")
            f.write("endsolid cube\n")


@pytest.mark.parametrize("ext", [".off", ".obj", ".ply", ".stl"])
def test_read_mesh_formats(ext, tmp_path):
    path = tmp_path / ("cube" + ext)
    write_cube(path)
    V, F = hvsa.read_mesh(path)  # os.PathLike
    assert V.dtype == np.float64 and V.shape == (8, 3)  # STL's soup welded
    assert F.dtype == np.int32 and F.shape == (12, 3)  # quads cut in two
    assert sorted(map(tuple, V.tolist())) == sorted(CUBE_V)
    assert np.allclose(face_areas(V, F), 0.5)
    # Oriented outwards: the enclosed volume is +1.
    volume = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6
    assert volume == pytest.approx(1.0)
    V2, F2 = hvsa.read_mesh(str(path))  # str
    assert np.array_equal(V, V2) and np.array_equal(F, F2)


def test_read_mesh_errors(tmp_path):
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    with pytest.raises(hvsa.InputError) as error:
        hvsa.read_mesh(bad)
    assert str(error.value).startswith(f"{bad}:6: "), str(error.value)
    assert isinstance(error.value, hvsa.Error) and isinstance(error.value, ValueError)

    with pytest.raises(hvsa.InputError, match="missing.off: cannot open file"):
        hvsa.read_mesh(tmp_path / "missing.off")
    with pytest.raises(hvsa.InputError, match=r"unknown extension '\.xyz'"):
        hvsa.read_mesh(tmp_path / "mesh.xyz")
    nan = tmp_path / "nan.off"
    nan.write_text("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")
    with pytest.raises(hvsa.InputError, match=f"{nan}:"):
        hvsa.read_mesh(nan)


# ---------------------------------------------------------------------------
# Bad arrays and options: exceptions, never a crash

def with_value(array, row, value):
    array = np.array(array)
    array[row, 1] = value
    return array


def test_bad_arrays():
    V, F = grid(2)
    # @V and @F: the names the message gives the arrays (VA, FA for distance).
    cases = [
        (V[:, :2], F, ValueError, r"@V must have shape \(n, 3\) \(got \(9, 2\)\)"),
        (V.ravel(), F, ValueError, r"@V must have shape \(n, 3\) \(got \(27,\)\)"),
        (V, F[:, :2], ValueError, r"@F must have shape \(m, 3\)"),
        (V, np.zeros((0,)), ValueError, r"@F must have shape"),
        (V, F.astype(float), TypeError, "@F must be an array of integer vertex indices"),
        (V.astype(str), F, TypeError, "@V must be an array of real numbers"),
        ("not an array", F, TypeError, "@V must be an array of real numbers"),
        ([[0, 0], [1, 2, 3]], F, TypeError, "@V must be an array of real numbers"),  # ragged
        (V, np.where(F == 4, 9, F), ValueError, r"@F\[\d+, \d\] = 9 is not a vertex index \(@V has 9 rows\)"),
        (V, np.where(F == 4, -1, F), ValueError, r"= -1 is not a vertex index"),
        (with_value(V, 3, np.nan), F, ValueError, r"@V\[3\] is not finite"),
        (with_value(V, 3, -np.inf), F, ValueError, r"@V\[3\] is not finite"),
        (with_value(V, 3, 1e200), F, hvsa.InputError, ""),  # beyond the library's bounding box
        (np.zeros((0, 3)), np.zeros((0, 3), np.int32), hvsa.InputError, ""),
        (V, np.zeros((0, 3), np.int32), hvsa.InputError, "no face"),
        (V, np.zeros((0, 3)), hvsa.InputError, "no face"),  # empty: any dtype
    ]
    for Vb, Fb, kind, message in cases:
        for call, v, f in ((lambda: hvsa.approximate(Vb, Fb, k=1), "V", "F"),
                           (lambda: hvsa.distance(Vb, Fb, V, F), "VA", "FA")):
            with pytest.raises(kind, match=message.replace("@V", v).replace("@F", f)):
                call()
    # Lists, other dtypes and non-contiguous arrays are converted.
    r = hvsa.approximate(V.tolist(), F.tolist(), k=2)
    assert np.array_equal(r.labels, hvsa.approximate(V.astype(np.float32).astype(float), F.astype(np.uint16),
                                                     k=2).labels)
    strided = np.repeat(F, 2, axis=0)[::2]
    assert not strided.flags.c_contiguous
    assert np.array_equal(r.labels, hvsa.approximate(np.asfortranarray(V), strided, k=2).labels)
    with pytest.raises(ValueError, match=r"r partitions a mesh of 8 faces, F has 2 rows"):
        hvsa.project(V, F[:2], r)
    with pytest.raises(ValueError, match=r"r partitions a mesh of 8 faces"):
        hvsa.remesh(V, F[:2], r)
    with pytest.raises(hvsa.InputError, match="no face of positive area"):
        hvsa.distance(V, F, V, np.array([[0, 0, 0]], np.int32))


def test_bad_options():
    V, F = grid(2)
    with pytest.raises(hvsa.UsageError, match="k must be at least 1"):
        hvsa.approximate(V, F, k=0)
    with pytest.raises(hvsa.InputError, match="k"):
        hvsa.approximate(V, F, k=9)  # 8 faces
    with pytest.raises(TypeError, match="unexpected keyword argument 'kk'"):
        hvsa.approximate(V, F, kk=2)
    with pytest.raises(TypeError, match="k must be an integer"):
        hvsa.approximate(V, F, k=2.5)
    with pytest.raises(hvsa.UsageError, match=r"seed: -1 is out of range \(0 \.\. 18446744073709551615\)"):
        hvsa.approximate(V, F, seed=-1)
    with pytest.raises(hvsa.UsageError, match=r"k: 10000000000 is out of range"):
        hvsa.approximate(V, F, k=10**10)
    with pytest.raises(TypeError, match="tolerance must be a number"):
        hvsa.approximate(V, F, tolerance="small")
    with pytest.raises(hvsa.UsageError, match="metric: 'l3' is not one of l21, l2"):
        hvsa.approximate(V, F, metric="l3")
    with pytest.raises(hvsa.UsageError, match="unknown type 'box'"):
        hvsa.approximate(V, F, primitives=["plane", "box"])
    # Messages name the keywords, not the library's fields (planar.tolerance, max_teleports).
    for keywords, message in [(dict(tolerance=-1), "^tolerance must be"),
                              (dict(max_iterations=0), "^max_iterations must be at least 1"),
                              (dict(teleports=-1), "^teleports must be >= 0"),
                              (dict(hybrid_patience=-1), "^hybrid_patience must be >= 0"),
                              (dict(hybrid_teleport_iterations=0), "^hybrid_teleport_iterations must be")]:
        with pytest.raises(hvsa.UsageError, match=message):
            hvsa.approximate(V, F, k=2, **keywords)
    with pytest.raises(hvsa.UsageError, match="teleports"):
        hvsa.approximate(V, F, k=2, teleports="some")
    with pytest.raises(hvsa.UsageError, match="threads"):
        hvsa.approximate(V, F, k=2, threads=-2)
    with pytest.raises(TypeError, match="progress must be None or callable"):
        hvsa.approximate(V, F, k=2, progress=3)
    r = hvsa.approximate(V, F, k=2)
    with pytest.raises(hvsa.UsageError, match="faces: expected 'auto' or a count >= 1"):
        hvsa.remesh(V, F, r, faces=0)
    with pytest.raises(hvsa.UsageError, match="fit_power"):
        hvsa.remesh(V, F, r, fit_power=1)
    with pytest.raises(hvsa.UsageError, match="samples"):
        hvsa.distance(V, F, V, F, samples=-1)


def test_defaults_are_the_library_defaults():
    d = hvsa.option_defaults()
    assert d["k"] == 20 and d["metric"] == "l21" and d["seeding"] == "hierarchical" and d["seed"] == 0
    assert d["max_iterations"] == 200 and d["tolerance"] == 1e-4 and d["teleports"] == "all"
    assert d["type_margin"] == 0.1 and d["threads"] == 0 and d["progress"] is None
    assert d["primitives"] == ["plane", "sphere", "cylinder", "blend"]
    signature = inspect.signature(hvsa.approximate)
    assert list(signature.parameters)[:3] == ["V", "F", "k"]
    assert {n: p.default for n, p in list(signature.parameters.items())[2:]} == d
    assert "type_margin (default 0.1)" in hvsa.approximate.__doc__


# ---------------------------------------------------------------------------
# project, remesh, distance

def test_project_planar_mesh_is_exact():
    V, F = grid(8)
    r = hvsa.approximate(V, F, k=3)
    assert all(p["type"] == "plane" for p in r.proxies)
    P, F2 = hvsa.project(V, F, r)
    assert P.dtype == np.float64 and P.shape == V.shape and np.array_equal(F2, F) and F2.dtype == np.int32
    assert np.abs(P - V).max() < 1e-12


def test_project_onto_sphere():
    V, F = sphere()
    # Every other vertex 1 % off the sphere, in and out: the fitted sphere
    # passes through none of them, and projection must move them.
    c = np.array([0.5, -1.0, 2.0])
    V = c + (V - c) * (1 + 0.01 * np.where(np.arange(len(V)) % 2 == 0, 1.0, -1.0))[:, None]
    r = hvsa.approximate(V, F, k=1, primitives=["plane", "sphere"])
    (proxy,) = r.proxies
    assert proxy["type"] == "sphere" and proxy["face_count"] == len(F) and proxy["faces"] == list(range(len(F)))
    center, radius = np.array(proxy["parameters"]["center"]), proxy["parameters"]["radius"]
    assert np.allclose(center, [0.5, -1.0, 2.0], atol=0.02) and radius == pytest.approx(1.5, abs=0.02)
    P, _ = hvsa.project(V, F, r)
    # Every vertex on the sphere of proxies.json, and moved.
    assert np.abs(np.linalg.norm(P - center, axis=1) - radius).max() < 1e-9
    assert np.abs(P - V).max() > 1e-4


def test_remesh(fandisk, fandisk_result):
    V, F = fandisk
    r = fandisk_result
    coarse = hvsa.remesh(V, F, r, faces=300)
    assert isinstance(coarse, hvsa.Remeshed)
    Vc, Fc, regions, info = coarse
    assert Vc.dtype == np.float64 and Vc.ndim == 2 and Vc.shape[1] == 3
    assert Fc.dtype == np.int32 and Fc.ndim == 2 and Fc.shape[1] == 3 and 0 < len(Fc) <= 300
    assert Fc.min() >= 0 and Fc.max() < len(Vc)
    assert regions.dtype == np.int32 and regions.shape == (len(Fc),)
    assert set(regions.tolist()) == set(range(24))  # every region keeps triangles
    assert info["triangles"] == len(Fc) and info["vertices"] == len(Vc) and info["target_faces"] == 300
    assert info["target_reached"] and info["placement"] == "quadric" and info["variant"] == "default"
    d = hvsa.distance(V, F, Vc, Fc, samples=20000)
    assert 0 < d["hausdorff"]["relative"] < 0.05
    auto = hvsa.remesh(V, F, r, variant="paper", threads=1)
    assert auto.info["target_faces"] == 16 * 24 and auto.info["fit_rounds"] == 0
    assert len(auto.faces) <= 16 * 24


def test_distance_values():
    V, F = grid(10, normal=(0, 0, 1))
    d = hvsa.distance(V, F, V, F, samples=10000)
    assert d["hausdorff"]["absolute"] < 1e-12 and d["rms"]["absolute"] < 1e-12
    assert d["diagonal"] == pytest.approx(2 * math.sqrt(2))
    # The same square lifted by 0.25: every point is 0.25 away, both ways.
    d = hvsa.distance(V, F, V + [0, 0, 0.25], F, samples=10000)
    assert d["hausdorff"]["absolute"] == pytest.approx(0.25, abs=1e-12)
    assert d["rms"]["absolute"] == pytest.approx(0.25, abs=1e-12)
    assert d["a_to_b"]["max"] == pytest.approx(0.25, abs=1e-12)
    assert d["hausdorff"]["relative"] == pytest.approx(0.25 / d["diagonal"])
    assert d["samples"]["a"] >= 10000 + len(V)
    # One-sided: a small square inside a big one is near it; the big one is not near the small one.
    Vs, Fs = grid(4, normal=(0, 0, 1), size=1.0)
    d = hvsa.distance(Vs, Fs, V, F, samples=10000)
    assert d["a_to_b"]["max"] < 1e-12 and d["b_to_a"]["max"] == pytest.approx(math.sqrt(2), abs=1e-9)


# ---------------------------------------------------------------------------
# Determinism, progress, threads and the GIL

def test_determinism(fandisk, fandisk_result):
    V, F = fandisk
    again = hvsa.approximate(V, F, k=24, threads=1)
    assert np.array_equal(again.labels, fandisk_result.labels) and again.proxies == fandisk_result.proxies
    a = hvsa.approximate(V, F, k=24, seeding="random", seed=1, teleports=0, primitives="plane")
    b = hvsa.approximate(V, F, k=24, seeding="random", seed=1, teleports=0, primitives="plane")
    c = hvsa.approximate(V, F, k=24, seeding="random", seed=2, teleports=0, primitives="plane")
    assert np.array_equal(a.labels, b.labels) and a.energy == b.energy
    assert not np.array_equal(a.labels, c.labels)  # the seed is used
    assert a.report["options"]["seed"] == 1 and a.report["options"]["primitives"] == "plane"


def test_inconsistent_orientation_is_repaired(fandisk, fandisk_result):
    # Every third triangle listed backwards (arrays from another tool): the
    # faces are oriented as read_mesh orients a file's, the majority winning,
    # so the result is the consistent mesh's; without it the energy was
    # thousands of times higher (every other triangle: 16000 times).
    V, F = fandisk
    flipped = np.array(F, copy=True)
    flipped[::3] = flipped[::3, ::-1]
    r = hvsa.approximate(V, flipped, k=24)
    assert np.array_equal(r.labels, fandisk_result.labels)
    assert r.energy == pytest.approx(fandisk_result.energy, rel=1e-12)
    assert [p["normal_flipped"] for p in r.proxies] == [p["normal_flipped"] for p in fandisk_result.proxies]
    assert np.array_equal(flipped[1::3], np.asarray(F)[1::3]) and not np.array_equal(flipped, F)  # F untouched


def test_labels_and_proxies_agree(fandisk_result):
    r = fandisk_result
    assert not r.labels.flags.writeable
    assert [p["id"] for p in r.proxies] == list(range(24)) and r.k == 24
    for p in r.proxies:
        assert np.array_equal(np.flatnonzero(r.labels == p["id"]), p["faces"]) and p["face_count"] == len(p["faces"])
    assert sum(p["energy"] for p in r.proxies) == pytest.approx(r.energy, rel=1e-9)
    assert r.report["regions"] == 24 and r.report["energy"] == r.energy


def test_progress_callback():
    V, F = torus(24, 12)
    calls = []
    r = hvsa.approximate(V, F, k=6, progress=calls.append)
    assert calls and {"phase", "stage", "iteration", "proxies", "energy", "fraction"} <= set(calls[0])
    assert {c["phase"] for c in calls} >= {"seeding", "lloyd"} and calls[-1]["proxies"] == 6
    # An exception of the callback stops the run and comes out as it is.
    def stop(p):
        if len(calls) > 2:
            raise KeyError("stop here")
        calls.append(p)
    calls.clear()
    with pytest.raises(KeyError, match="stop here"):
        hvsa.approximate(V, F, k=6, progress=stop)
    assert len(calls) == 3
    assert np.array_equal(hvsa.approximate(V, F, k=6).labels, r.labels)  # and nothing is left behind
    phases = []
    hvsa.remesh(V, F, r, faces=100, progress=lambda p: phases.append(p["phase"]))
    assert set(phases) <= {"collapse", "fit", "self-intersection check"} and "collapse" in phases


def ticks_during(call):
    """Runs call() while another Python thread ticks every millisecond; returns
    the result, the ticks made during the call and its seconds. A call that
    holds the GIL lets no tick happen until it returns."""
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    while not ticks:
        time.sleep(0.001)
    start = time.perf_counter()
    result = call()
    end = time.perf_counter()
    stop.set()
    thread.join()
    return result, sum(start < t < end for t in ticks), end - start


def test_gil_is_released(tmp_path):
    V, F = torus(160, 160)  # 51200 faces
    assert len(F) == 51200
    r, ticks, seconds = ticks_during(lambda: hvsa.approximate(V, F, k=24, primitives="plane"))
    # Holding the GIL would allow no tick at all; a 1 ms tick makes dozens.
    assert ticks >= 10, f"{ticks} ticks in {seconds:.2f} s of approximate"
    _, ticks, seconds = ticks_during(lambda: hvsa.distance(V, F, V, F, samples=400000))
    assert ticks >= 10, f"{ticks} ticks in {seconds:.2f} s of distance"
    _, ticks, seconds = ticks_during(lambda: hvsa.remesh(V, F, r, faces=2000))
    assert ticks >= 10, f"{ticks} ticks in {seconds:.2f} s of remesh"
    path = tmp_path / "torus.off"
    write_off(path, *torus(200, 125))
    _, ticks, seconds = ticks_during(lambda: hvsa.read_mesh(path))
    assert ticks >= 5, f"{ticks} ticks in {seconds:.2f} s of read_mesh"


def test_concurrent_calls_agree():
    V, F = torus(40, 20)
    expected = hvsa.approximate(V, F, k=8)
    results = [None] * 4

    def run(i):
        results[i] = hvsa.approximate(V, F, k=8)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert np.array_equal(r.labels, expected.labels) and r.proxies == expected.proxies


def test_interrupt_stops_a_call():
    V, F = torus(160, 160)
    # Ctrl-C a second into a run of several seconds: the run stops at its next
    # step instead of returning (then KeyboardInterrupt would come after the
    # assignment).
    timer = threading.Timer(1.0, _thread.interrupt_main)
    result = None
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            result = hvsa.approximate(V, F, k=64, primitives="plane,sphere,cylinder,cone,torus,blend")
            time.sleep(5)  # not reached when the call was interrupted; else the signal lands here
    finally:
        timer.cancel()
    assert result is None


def test_source_tree_without_module():
    """python/hvsa of the source tree, where no compiled module is: it imports
    (python3 -m hvsa.batch needs nothing more), and its API says what is missing."""
    source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    code = ("import hvsa\n"
            "try:\n    hvsa.approximate\nexcept ImportError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=source, env=dict(os.environ, PYTHONPATH=source),
                         check=True, capture_output=True, text=True).stdout
    assert "needs the compiled module hvsa._hvsa" in out and "hvsa_python" in out
