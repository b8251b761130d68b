#!/usr/bin/env python3
"""Writes the reader seed corpora fuzz/corpus/read_*/ (small hand-made files,
valid and broken). Run from anywhere; overwrites the files it writes.
The binary harnesses take framed inputs (fuzz/reader_inputs.h): PLY binary a
mode byte (odd: big endian) then the header after the format line; STL
binary a mode byte (odd: a 4-byte count follows) then the records."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE_V = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
CUBE_Q = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]


def write(harness, name, data):
    d = os.path.join(HERE, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def off(vs, fs, head="OFF"):
    s = f"{head}\n{len(vs)} {len(fs)} 0\n"
    s += "".join(" ".join(map(str, v)) + "\n" for v in vs)
    s += "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in fs)
    return s


# OFF
write("read_off", "tetra.off", off(TET_V, TET_F))
write("read_off", "cube_quads.off", off(CUBE_V, CUBE_Q))
write("read_off", "pentagon.off", off([(0, 0, 0), (2, 0, 0), (2, 2, 0), (1, 1, 0), (0, 2, 0)], [(0, 1, 2, 3, 4)]))
write("read_off", "comments.off", "# c\nOFF # header\n\n4 2 0\n0 0 0\n1 0 0\n1 1 0 # v\n0 1 0\n3 0 1 2\n3 0 2 3\n")
write("read_off", "coff.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n")
write("read_off", "noff.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 1 0 0\n")
write("read_off", "4off.off", "4OFF\n3 1 0\n0 0 0 1\n2 0 0 2\n0 3 0 3\n3 0 1 2\n")
write("read_off", "counts_on_header.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("read_off", "binary.off", b"OFF BINARY\n" + struct.pack(">3i", 3, 1, 0) + struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack(">5i", 3, 0, 1, 2, 0))
write("read_off", "bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
write("read_off", "two_gon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")
write("read_off", "nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("read_off", "truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n")
write("read_off", "huge_counts.off", "OFF\n99999999 99999999 2147483647\n0 0 0\n")
write("read_off", "fraction.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1.7\n")
write("read_off", "trailing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n")

# OBJ
write("read_obj", "tetra.obj", "".join(f"v {x} {y} {z}\n" for x, y, z in TET_V) + "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in TET_F))
write("read_obj", "cube_quads.obj", "# cube\no cube\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in CUBE_V) + "".join("f " + " ".join(str(i + 1) for i in q) + "\n" for q in CUBE_Q))
write("read_obj", "slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf 1//1 3//1 2//1\n")
write("read_obj", "negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\ng g1\nusemtl m\ns off\n")
write("read_obj", "tabs_lines.obj", "v\t0 0 0\nv 1\t0 0\nv 0 1 0\nl 1 2\nf\t1\t2\t3\n")
write("read_obj", "index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
write("read_obj", "index_n_plus_1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
write("read_obj", "garbled_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 abc\n")
write("read_obj", "unknown.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nxyz 1\nf 1 2 3\n")
write("read_obj", "inf.obj", "v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write("read_obj", "no_faces.obj", "v 0 0 0\n")


def ply_header(fmt, nv, nf, vtype="float", extra_v="", itype="int", ltype="uchar", fname="vertex_indices"):
    return (f"ply\nformat {fmt} 1.0\ncomment hand-made\nelement vertex {nv}\n"
            f"property {vtype} x\nproperty {vtype} y\nproperty {vtype} z\n{extra_v}"
            f"element face {nf}\nproperty list {ltype} {itype} {fname}\nend_header\n")


# PLY ASCII
write("read_ply_ascii", "tetra.ply", ply_header("ascii", 4, 4) + "".join(f"{x} {y} {z}\n" for x, y, z in TET_V) + "".join(f"3 {a} {b} {c}\n" for a, b, c in TET_F))
write("read_ply_ascii", "quads_colors.ply", ply_header("ascii", 8, 6, "double", "property uchar red\nproperty uchar green\nproperty uchar blue\n", "uint", "uint8", "vertex_index") + "".join(f"{x} {y} {z} 10 20 30\n" for x, y, z in CUBE_V) + "".join("4 " + " ".join(map(str, q)) + "\n" for q in CUBE_Q))
write("read_ply_ascii", "no_z.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n")
write("read_ply_ascii", "int_x.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("read_ply_ascii", "long_list.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n")
write("read_ply_ascii", "bad_index.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n")
write("read_ply_ascii", "float_overflow.ply", ply_header("ascii", 3, 1) + "1e39 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("read_ply_ascii", "halfedge.ply", ply_header("ascii", 3, 1)[:-len("end_header\n")] + "element halfedge 1\nproperty uint source\nproperty uint target\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1\n")

# PLY binary: mode byte, then the header after the format line, then the data.
def ply_binary(big, vtype, itype, ltype, vs, fs, extra=b""):
    e = ">" if big else "<"
    header = ply_header("x", len(vs), len(fs), vtype, "", itype, ltype)
    header = header[header.index("\n", header.index("format")) + 1:].encode()
    vc = {"float": "f", "double": "d"}[vtype]
    ic = {"int": "i", "uint": "I"}[itype]
    lc = {"uchar": "B", "int": "i", "ushort": "H"}[ltype]
    data = b"".join(struct.pack(e + "3" + vc, *v) for v in vs)
    data += b"".join(struct.pack(e + lc + str(len(f)) + ic, len(f), *f) for f in fs)
    return bytes([1 if big else 0]) + header + data + extra


write("read_ply_binary", "tetra_le.bin", ply_binary(False, "float", "int", "uchar", TET_V, TET_F))
write("read_ply_binary", "tetra_be.bin", ply_binary(True, "double", "uint", "int", TET_V, TET_F))
write("read_ply_binary", "cube_quads_le.bin", ply_binary(False, "double", "int", "ushort", CUBE_V, CUBE_Q))
write("read_ply_binary", "nan_be.bin", ply_binary(True, "float", "int", "uchar", [(float("nan"), 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]))
write("read_ply_binary", "bad_index_le.bin", ply_binary(False, "float", "int", "uchar", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 7)]))
write("read_ply_binary", "trailing_le.bin", ply_binary(False, "float", "int", "uchar", TET_V, TET_F, b"\x01\x02"))
write("read_ply_binary", "truncated_be.bin", ply_binary(True, "float", "int", "uchar", TET_V, TET_F)[:-5])

# STL ASCII
def stl_ascii(tris, solid="solid", facet="facet"):
    s = f"{solid} hand\n"
    for t in tris:
        s += f" {facet} normal 0 0 1\n  outer loop\n" + "".join(f"   vertex {x} {y} {z}\n" for x, y, z in t) + "  endloop\n endfacet\n"
    return s + "endsolid hand\n"


TET_T = [[TET_V[i] for i in f] for f in TET_F]
write("read_stl_ascii", "tetra.stl", stl_ascii(TET_T))
write("read_stl_ascii", "upper.stl", stl_ascii(TET_T, "SOLID", "FACET").replace("vertex", "VERTEX"))
write("read_stl_ascii", "bom.stl", "\ufeff" + stl_ascii(TET_T[:1]))
write("read_stl_ascii", "two_vertices.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid a\n")
write("read_stl_ascii", "no_endsolid.stl", stl_ascii(TET_T).replace("endsolid hand\n", ""))
write("read_stl_ascii", "nan.stl", stl_ascii([[(0, 0, 0), (1, 0, 0), ("nan", 1, 0)]]))
write("read_stl_ascii", "short.stl", "solid x\n")


# STL binary: mode byte (odd: a 4-byte count follows), then 50-byte records.
def stl_records(tris):
    return b"".join(struct.pack("<12fH", 0, 0, 1, *[c for v in t for c in v], 0) for t in tris)


write("read_stl_binary", "tetra.bin", b"\x00" + stl_records(TET_T))
write("read_stl_binary", "welded_cube.bin", b"\x00" + stl_records([[CUBE_V[q[0]], CUBE_V[q[1]], CUBE_V[q[2]]] for q in CUBE_Q] + [[CUBE_V[q[0]], CUBE_V[q[2]], CUBE_V[q[3]]] for q in CUBE_Q]))
write("read_stl_binary", "count_too_large.bin", b"\x01" + struct.pack("<I", 9) + stl_records(TET_T))
write("read_stl_binary", "count_too_small.bin", b"\x01" + struct.pack("<I", 2) + stl_records(TET_T))
write("read_stl_binary", "nan.bin", b"\x00" + stl_records([[(0, 0, 0), (1, 0, 0), (float("nan"), 1, 0)]]))
write("read_stl_binary", "partial_record.bin", b"\x00" + stl_records(TET_T) + b"\x00" * 20)
