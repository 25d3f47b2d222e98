#!/usr/bin/env python3
"""Write the seed corpora of every fuzz target into fuzz/corpus/<target>/ (small valid
files, a few damaged ones). Run from the fuzz folder: python3 seeds/make_seeds.py [3dtk-dir]"""
import os, struct, sys

out = "corpus"
def put(target, name, data):
    d = os.path.join(out, target); os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())

pts = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 0.5), (0.5, 0.5, float("nan"))]

# ---- PLY
def ply_header(fmt, nv, props, nf=0, extra=""):
    h = f"ply\nformat {fmt} 1.0\ncomment made by make_seeds\n{extra}element vertex {nv}\n"
    h += "".join(f"property {t} {n}\n" for t, n in props)
    if nf:
        h += f"element face {nf}\nproperty list uchar int vertex_indices\n"
    return h + "end_header\n"
PREFIX_A = "ply\nformat ascii 1.0\n"
a = ply_header("ascii", 5, [("float", "x"), ("float", "y"), ("float", "z"), ("uchar", "intensity")], 1)
a += "".join(f"{x} {y} {z} {i}\n" for i, (x, y, z) in enumerate(pts)) + "3 0 1 2\n"
put("ply_ascii", "xyz_i_face", a[len(PREFIX_A):])
b = ply_header("ascii", 3, [("double", "x"), ("double", "y"), ("double", "z"), ("uchar", "red"), ("uchar", "green"), ("uchar", "blue"), ("float", "nx"), ("float", "ny"), ("float", "nz")], extra="comment georef_offset 500000 4000000 0\n")
b += "1 2 3 255 0 0 0 0 1\n4 5 6 0 255 0 0 0 1\n7 8 9 0 0 255 0 0 1\n"
put("ply_ascii", "rgb_normals_georef", b[len(PREFIX_A):])
put("ply_ascii", "huge_count", "element vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n")
mesh_ascii = a
put("ply_mesh", "ascii_mesh", mesh_ascii)

def ply_bin(endian, nf=1, huge=False):
    fmt = "binary_little_endian" if endian == "<" else "binary_big_endian"
    h = ply_header(fmt, 5 if not huge else 10**12, [("float", "x"), ("float", "y"), ("float", "z"), ("ushort", "intensity"), ("list", "uchar int ignored")] if False else [("float", "x"), ("float", "y"), ("float", "z"), ("ushort", "intensity")], nf)
    body = b"".join(struct.pack(endian + "fffH", x, y, z, i) for i, (x, y, z) in enumerate(pts))
    body += b"".join(struct.pack(endian + "Biii", 3, 0, 1, 2) for _ in range(nf))
    return h.encode(), body
for e, sel in (("<", 0), (">", 1)):
    h, body = ply_bin(e)
    pre = len(("ply\nformat %s 1.0\n" % ("binary_little_endian" if e == "<" else "binary_big_endian")).encode())
    put("ply_binary", f"bin{sel}", bytes([sel]) + h[pre:] + body)
    put("ply_binary", f"bin{sel}_strict", bytes([sel | 2]) + h[pre:] + body)
    put("ply_mesh", f"bin_mesh{sel}", h + body)
    put("ply_binary", f"bin{sel}_truncated", bytes([sel]) + h[pre:] + body[:17])
h, body = ply_bin("<", huge=True)
put("ply_binary", "huge_count", bytes([0]) + h[len(b"ply\nformat binary_little_endian 1.0\n"):] + body)
# list property skipped in vertex element, and an unknown element
lh = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar float extra\nelement camera 1\nproperty float fov\nend_header\n"
lb = struct.pack("<fffBff", 1, 2, 3, 2, 0.5, 0.25) + struct.pack("<fffB", 4, 5, 6, 0) + struct.pack("<f", 60)
put("ply_binary", "list_prop", bytes([0]) + lh.encode() + lb)

# ---- PCD
def pcd_header(fields, size, ty, count, w, h, data):
    return (f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {ty}\n"
            f"COUNT {count}\nWIDTH {w}\nHEIGHT {h}\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS {w*h}\nDATA {data}\n")
put("pcd", "ascii", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 5, 1, "ascii") + "".join(f"{x} {y} {z} {i}\n" for i, (x, y, z) in enumerate(pts)))
rgb = struct.unpack("<f", struct.pack("<I", 0x00FF8040))[0]
put("pcd", "ascii_rgb_organised", pcd_header("x y z rgb", "4 4 4 4", "F F F F", "1 1 1 1", 2, 2, "ascii") + "0 0 0 %r\n1 0 0 %r\nnan nan nan 0\n1 1 1 %r\n" % (rgb, rgb, rgb))
binb = b"".join(struct.pack("<fffI", x, y, z, 0xFF00FF) for (x, y, z) in pts)
put("pcd", "binary", pcd_header("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1", 5, 1, "binary").encode() + binb)
def lzf_literal(raw):
    o = bytearray()
    for i in range(0, len(raw), 32):
        c = raw[i:i+32]; o.append(len(c) - 1); o += c
    return bytes(o)
cols = b"".join(struct.pack("<5f", *[p[k] for p in pts]) for k in range(3)) + struct.pack("<5f", *range(5))
comp = lzf_literal(cols)
put("pcd", "binary_compressed", pcd_header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 5, 1, "binary_compressed").encode() + struct.pack("<II", len(comp), len(cols)) + comp)
put("pcd", "binary_compressed_huge", pcd_header("x y z", "4 4 4", "F F F", "1 1 1", 5, 1, "binary_compressed").encode() + struct.pack("<II", 0xFFFFFFF0, 0xFFFFFFF0) + comp)
# structure-aware compressed target: [layout sel][width u16] + body
cols3 = b"".join(struct.pack("<5f", *[p[k] for p in pts]) for k in range(3))
c3 = lzf_literal(cols3)
put("pcd_compressed", "xyz5", bytes([0]) + struct.pack("<H", 5) + struct.pack("<II", len(c3), len(cols3)) + c3)
c4 = lzf_literal(cols)
put("pcd_compressed", "xyzi5", bytes([1]) + struct.pack("<H", 5) + struct.pack("<II", len(c4), len(cols)) + c4)
# a real back-reference: ctrl >= 32
backref = bytes([3]) + b"\x00\x00\x80\x3f" + bytes([(1 << 5) | 0, 3])  # literal 4 bytes, then copy len 3 from offset 4
put("pcd_compressed", "backref", bytes([0]) + struct.pack("<H", 1) + struct.pack("<II", len(backref), 12) + backref)

# ---- XYZ
put("xyz", "plain", bytes([0]) + b"".join(f"{x} {y} {z}\n".encode() for x, y, z in pts))
put("xyz", "header_csv", bytes([8]) + b"x,y,z,intensity\n" + b"".join(f"{x},{y},{z},{i}\n".encode() for i, (x, y, z) in enumerate(pts)))
put("xyz", "comments_rgb", bytes([0]) + b"# comment\n1 2 3 10 20 30\n4 5 6 40 50 60\n\n7 8 9 1 2 3\r\n")
put("xyz", "spec6", bytes([2]) + b"1 2 3 0.5 9 20.5\n1e3 -2E-3 3 1 2 3\n")
put("xyz", "strict_nan", bytes([4]) + b"1 2 3\nnan 2 3\ninf -inf 0\n")

# ---- LAS 1.2, point format 0 and 2
def las(fmt, n, scale=0.01):
    rec = {0: 20, 1: 28, 2: 26, 3: 34}[fmt]
    hdr = bytearray(227)
    hdr[0:4] = b"LASF"
    struct.pack_into("<BB", hdr, 24, 1, 2)
    hdr[26:58] = b"make_seeds".ljust(32, b"\0")
    hdr[58:90] = b"fuzz".ljust(32, b"\0")
    struct.pack_into("<HHHIIBHI", hdr, 90, 1, 2024, 227, 227, 0, fmt, rec, n)
    struct.pack_into("<5I", hdr, 111, n, 0, 0, 0, 0)
    struct.pack_into("<3d", hdr, 131, scale, scale, scale)
    struct.pack_into("<3d", hdr, 155, 0, 0, 0)
    struct.pack_into("<6d", hdr, 179, 10, 0, 10, 0, 10, 0)
    body = bytearray()
    for i in range(n):
        r = struct.pack("<iiiHBBbBH", i * 100, i * 50, i * 25, i * 10, 0x11, 2, 0, 0, 0)
        if fmt in (1, 3): r += struct.pack("<d", 0.0)
        if fmt in (2, 3): r += struct.pack("<HHH", 65535, 0, 256 * i)
        body += r
    return bytes(hdr) + bytes(body)
def las14(n, evlr_len=16):
    hdr = bytearray(las(0, 0)[:227]) + bytearray(375 - 227)
    struct.pack_into("<BB", hdr, 24, 1, 4)
    struct.pack_into("<HII", hdr, 94, 375, 375, 0)
    struct.pack_into("<I", hdr, 107, n)
    body = b"".join(struct.pack("<iiiHBBbBH", i * 100, i * 50, i * 25, i, 0x11, 2, 0, 0, 0) for i in range(n))
    struct.pack_into("<QIQ", hdr, 235, 375 + len(body), 1, n)
    evlr = struct.pack("<H16sHQ32s", 0, b"fuzz", 1, evlr_len, b"seed") + bytes(evlr_len)
    return bytes(hdr) + body + evlr
put("las", "las14_evlr", las14(4))
put("las", "fmt0", las(0, 5))
put("las", "fmt2", las(2, 4))
put("las", "fmt3", las(3, 3))
big = bytearray(las(0, 2)); struct.pack_into("<I", big, 107, 0xFFFFFFFF); put("las", "huge_count", bytes(big))

# ---- 3DTK
sample = sys.argv[1] if len(sys.argv) > 1 else ""
lines = []
if sample and os.path.isfile(os.path.join(sample, "scan000.3d")):
    with open(os.path.join(sample, "scan000.3d"), "rb") as f:
        lines = [f.readline() for _ in range(40)]
put("dtk_scan", "sample_uos", bytes([0]) + b"".join(lines) if lines else bytes([0]) + b"10 0 0\n0 10 0\n")
put("dtk_scan", "uosr", bytes([0]) + b"100 0 0 0.5\n0 100 0 0.25\n0 0 100 0.125\n")
put("dtk_scan", "uosr_temp", bytes([1]) + b"100 0 0 21.5\n0 100 0 22.0\n0 0 100 23.5\n")
put("dtk_scan", "wxh", bytes([0]) + b"3 x 1\n100 0 0\n0 100 0\n0 0 100\n")
put("dtk_scan", "rgb", bytes([0]) + b"100 0 0 255 0 0\n0 100 0 0 255 0\n")
put("dtk_scan", "rrgbt", bytes([0]) + b"100 0 0 0.5 1 2 3 20\n0 100 0 0.5 4 5 6 21\n")
put("dtk_pose", "pose", bytes([0]) + b"10 20 30\n0 90 0\n")
put("dtk_pose", "pose_sample", bytes([0]) + b"-14.6 0.74 24.9\n0.0 -45.2 0.9\n")
ident = " ".join(["1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "100", "0", "0", "1"])
put("dtk_pose", "frames", bytes([1]) + f"{ident} 2\n{ident} 1\n".encode())

# ---- raw float32 records: [layout sel] + records
put("raw", "xyz", bytes([0]) + b"".join(struct.pack("<3f", *p) for p in pts))
put("raw", "kitti", bytes([1]) + b"".join(struct.pack("<4f", x, y, z, i / 4) for i, (x, y, z) in enumerate(pts)))
put("raw", "nuscenes", bytes([2]) + b"".join(struct.pack("<5f", x, y, z, 7, i) for i, (x, y, z) in enumerate(pts)))
put("raw", "sunrgbd_strict", bytes([3 | 4]) + b"".join(struct.pack("<6f", x, y, z, 0.5, 1.0, 0.0) for (x, y, z) in pts))
put("raw", "leftover", bytes([1]) + b"".join(struct.pack("<4f", x, y, z, 1) for (x, y, z) in pts) + b"\0\0\0")

# ---- streaming vs whole-file: [format % 6 | chunk << 3 | strict 0x20 | rgb 0x40] + file
def corpus(target):
    d = os.path.join(out, target)
    return [open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d))]
PLY_PRE = {0: b"ply\nformat binary_little_endian 1.0\n", 1: b"ply\nformat binary_big_endian 1.0\n"}
for k, s in enumerate(corpus("ply_binary")):
    put("stream_vs_whole", f"ply_bin{k}", bytes([0 | ((k % 4) << 3)]) + PLY_PRE[s[0] & 1] + s[1:])
for k, s in enumerate(corpus("ply_ascii")):
    put("stream_vs_whole", f"ply_ascii{k}", bytes([0 | (1 << 3)]) + PREFIX_A.encode() + s)
for k, s in enumerate(corpus("pcd")):
    put("stream_vs_whole", f"pcd{k}", bytes([1 | ((k % 4) << 3)]) + s)
for k, s in enumerate(corpus("xyz")):
    put("stream_vs_whole", f"xyz{k}", bytes([2 | ((k % 4) << 3)]) + s[1:])
for k, s in enumerate(corpus("las")):
    put("stream_vs_whole", f"las{k}", bytes([3 | ((k % 4) << 3)]) + s)
for k, s in enumerate(corpus("raw")):
    put("stream_vs_whole", f"raw{k}", bytes([4 | ((k % 4) << 3) | (0x40 if k == 3 else 0)]) + s[1:])
for k, s in enumerate(corpus("dtk_scan")):
    put("stream_vs_whole", f"dtk{k}", bytes([5 | ((k % 4) << 3)]) + s[1:])

# ---- voxel map (mb-voxel-planes io.rs layout)
def checksum(b):
    M = (1 << 64) - 1
    h = 0x243F6A8885A308D3
    n8 = len(b) // 8 * 8
    rot = lambda v: ((v << 5) | (v >> 59)) & M
    for i in range(0, n8, 8):
        h = ((rot(h) ^ struct.unpack_from("<Q", b, i)[0]) * 0x9E3779B97F4A7C15) & M
    for c in b[n8:]:
        h = ((rot(h) ^ c) * 0x9E3779B97F4A7C15) & M
    return h ^ (h >> 29)
def vmap(attrs):
    voxels = []
    for k in [(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0), (1, 1, 0)]:
        ps = [(0.1 + 0.2 * a, 0.1 + 0.2 * b, 0.5 + 0.01 * a * b) for a in range(3) for b in range(3)]
        n = len(ps)
        s1 = [sum(p[i] for p in ps) for i in range(3)]
        s2 = [sum(p[i] * p[j] for p in ps) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
        voxels.append((k, n, s1, s2))
    flags = 1 if attrs else 0
    b = bytearray(b"MBVOXMAP") + struct.pack("<IIdQQ", 1, flags, 0.5, len(voxels), sum(v[1] for v in voxels))
    for k, n, s1, s2 in voxels:
        b += struct.pack("<3iI3f3d6d", *k, n, 0.0, 0.0, 10.0, *s1, *s2)
        if attrs:
            b += struct.pack("<2d2I", 3.0, 0.0, n, 0)
    return bytes(b)
for attrs in (False, True):
    body = vmap(attrs)
    put("voxel_map", f"fixed{int(attrs)}", bytes([1]) + body)
    put("voxel_map", f"raw{int(attrs)}", bytes([0]) + body + struct.pack("<Q", checksum(body)))
put("voxel_map", "huge_count", bytes([1]) + body[:24] + struct.pack("<Q", 10**12) + body[32:])

# ---- GLB: one triangle (positions, u16 indices), a damaged count, a truncated file
def glb(count=3, truncate=None):
    import json
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
           "nodes": [{"mesh": 0, "translation": [500000.5, 4000000.25, 10]}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
           "buffers": [{"byteLength": len(pos) + len(idx)}],
           "bufferViews": [{"buffer": 0, "byteLength": len(pos)},
                           {"buffer": 0, "byteOffset": len(pos), "byteLength": 6}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3",
                          "min": [0, 0, 0], "max": [1, 1, 0]},
                         {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]}
    j = json.dumps(doc).encode()
    j += b" " * (-len(j) % 4)
    b = pos + idx
    total = 12 + 8 + len(j) + 8 + len(b)
    out = struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(j), 0x4E4F534A) + j
    out += struct.pack("<II", len(b), 0x004E4942) + b
    return out[:truncate] if truncate else out
put("glb", "triangle", glb())
put("glb", "huge_count", glb(count=10**9))
put("glb", "truncated", glb(truncate=60))
print("seeds written to", out)
