"""What meshbench's Python peer runners share: the command line, the input meshbench writes,
the repeat loop, normals flipped towards each point's sensor, the mesh output and the result
line.

A runner is called as   RUNNER METHOD INPUT.ply OUTPUT.ply [--key value ...]
INPUT is binary little-endian PLY with one vertex element of double x y z (the point, world
frame) and double vx vy vz (the sensor position it was seen from), as meshbench writes it.
The runner prints one line, PEER_RESULT {json}, with the library's name and version, the
phase times of every repeat ("repeats": [[["normals", s], ["mesh", s]], ...], seconds, in the
order the phases ran; reading and writing files excluded), the mesh counts and the parameters
used, and writes the last repeat's mesh as binary PLY.
"""
import json
import sys
import time

import numpy as np

INPUT_PROPERTIES = ["x", "y", "z", "vx", "vy", "vz"]


class Options:
    """`--key value` pairs after METHOD INPUT OUTPUT."""

    def __init__(self, argv, methods):
        if len(argv) < 4 or argv[1] not in methods:
            sys.exit("usage: %s {%s} INPUT.ply OUTPUT.ply [--key value ...]" % (argv[0], "|".join(methods)))
        self.method, self.input, self.output = argv[1], argv[2], argv[3]
        rest = argv[4:]
        if len(rest) % 2 or any(not k.startswith("--") for k in rest[::2]):
            sys.exit("options must be --key value pairs, got %r" % rest)
        self.values = {k[2:]: v for k, v in zip(rest[::2], rest[1::2])}

    def number(self, key, default=None):
        if key not in self.values:
            if default is None:
                sys.exit("--%s is required" % key)
            return default
        try:
            return float(self.values[key])
        except ValueError:
            sys.exit("--%s %s: not a number" % (key, self.values[key]))

    def integer(self, key, default=None):
        return int(self.number(key, default))


def read_input(path):
    """Points (N, 3) and sensor positions (N, 3), float64."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply") or end < 0:
        sys.exit("%s: not a PLY file" % path)
    header = data[:end].decode("ascii", "replace").split("\n")
    count, properties, binary_le = None, [], False
    for line in header:
        words = line.split()
        if words[:1] == ["format"]:
            binary_le = words[1] == "binary_little_endian"
        elif words[:2] == ["element", "vertex"]:
            count = int(words[2])
        elif words[:1] == ["property"]:
            if words[1] != "double":
                sys.exit("%s: property %s is not double" % (path, words[-1]))
            properties.append(words[2])
    if not binary_le or properties != INPUT_PROPERTIES or count is None:
        sys.exit("%s: expected binary_little_endian double x y z vx vy vz" % path)
    body = data[end + len(b"end_header\n"):]
    if len(body) < count * 48:
        sys.exit("%s: the header claims %d points, the file holds %d" % (path, count, len(body) // 48))
    records = np.frombuffer(body, dtype="<f8", count=count * 6).reshape(count, 6)
    return np.ascontiguousarray(records[:, :3]), np.ascontiguousarray(records[:, 3:])


def towards_sensors(points, sensors, normals):
    """Flip each normal so that it points towards its point's sensor."""
    away = np.einsum("ij,ij->i", sensors - points, normals) < 0
    normals[away] *= -1.0
    return normals


def write_mesh(path, vertices, triangles):
    """Binary PLY: float x y z, faces as uchar count + int indices; unreferenced vertices
    dropped."""
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    used = np.zeros(len(vertices), bool)
    used[triangles.ravel()] = True
    remap = np.cumsum(used) - 1
    vertices, triangles = vertices[used], remap[triangles]
    faces = np.empty(len(triangles), dtype=[("n", "u1"), ("ids", "<i4", 3)])
    faces["n"] = 3
    faces["ids"] = triangles
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\ncomment meshbench peer\n"
                 "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(vertices), len(triangles))).encode("ascii"))
        f.write(vertices.astype("<f4").tobytes())
        f.write(faces.tobytes())
    return len(vertices), len(triangles)


def run(options, library, mesh_once):
    """Call `mesh_once(points, sensors, timer)` --repeats times (stopping once --budget seconds
    have passed, after at least one); it returns (vertices, triangles, params) and marks the
    end of each timed phase with `timer(name)`, of untimed set-up with `timer(None)`. Writes the last mesh and prints the result line."""
    points, sensors = read_input(options.input)
    if len(points) == 0:
        sys.exit("%s holds no points" % options.input)
    repeats = max(1, options.integer("repeats", 1))
    budget = options.number("budget", 1e9)
    started = time.perf_counter()
    times = []
    for r in range(repeats):
        if r > 0 and time.perf_counter() - started > budget:
            break
        phases = {}
        last = [time.perf_counter()]

        def timer(name):
            now = time.perf_counter()
            if name is not None:
                phases[name] = phases.get(name, 0.0) + now - last[0]
            last[0] = now

        vertices, triangles, params = mesh_once(points, sensors, timer)
        times.append([[name, seconds] for name, seconds in phases.items()])
    v, t = write_mesh(options.output, vertices, triangles)
    print("PEER_RESULT " + json.dumps(dict(library=library, points=int(len(points)), vertices=v,
                                           triangles=t, repeats=times, params=params)))
    sys.stdout.flush()
