#!/usr/bin/env python3
"""Writes the unit cube (edge 1 m, centred at the origin, outward counter-clockwise faces) in the
formats the mesh tests read through assimp: OBJ (+MTL, two materials), ASCII STL, ASCII PLY and
glTF 2.0 with an embedded buffer. Run from this folder; the outputs are committed."""
import base64, json, struct

V = [(x, y, z) for z in (-0.5, 0.5) for y in (-0.5, 0.5) for x in (-0.5, 0.5)]  # bit i = +axis i
FACES = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
TRIS = [t for f in FACES for t in ((f[0], f[1], f[2]), (f[0], f[2], f[3]))]

with open("cube.mtl", "w") as f:
    f.write("newmtl Gold\nKd 1 0.8 0\nnewmtl Black\nKd 0 0 0\n")
with open("cube.obj", "w") as f:
    f.write("# unit cube: +x and -x faces use Gold, the others Black\nmtllib cube.mtl\n")
    for v in V:
        f.write("v %g %g %g\n" % v)
    for i, face in enumerate(FACES):
        f.write("usemtl %s\n" % ("Gold" if i < 2 else "Black"))
        f.write("f %d %d %d %d\n" % tuple(k + 1 for k in face))

def normal(t):
    a, b, c = (V[k] for k in t)
    u = [b[i] - a[i] for i in range(3)]; w = [c[i] - a[i] for i in range(3)]
    return (u[1]*w[2]-u[2]*w[1], u[2]*w[0]-u[0]*w[2], u[0]*w[1]-u[1]*w[0])

with open("cube.stl", "w") as f:
    f.write("solid cube\n")
    for t in TRIS:
        n = normal(t)
        f.write(" facet normal %g %g %g\n  outer loop\n" % n)
        for k in t:
            f.write("   vertex %g %g %g\n" % V[k])
        f.write("  endloop\n endfacet\n")
    f.write("endsolid cube\n")

with open("cube.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n")
    f.write("element face 12\nproperty list uchar int vertex_indices\nend_header\n")
    for v in V:
        f.write("%g %g %g\n" % v)
    for t in TRIS:
        f.write("3 %d %d %d\n" % t)

pos = b"".join(struct.pack("<3f", *v) for v in V)
idx = b"".join(struct.pack("<3H", *t) for t in TRIS)
buf = pos + idx
gltf = {
    "asset": {"version": "2.0"},
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
    "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                    {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx), "target": 34963}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [-0.5]*3, "max": [0.5]*3},
                  {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}],
}
with open("cube.gltf", "w") as f:
    json.dump(gltf, f, indent=1)

# Broken inputs for the error tests.
with open("empty.obj", "w") as f:
    f.write("# no faces at all\nv 0 0 0\nv 1 0 0\n")
with open("garbage.stl", "w") as f:
    f.write("this is not a mesh file of any kind \x01\x02\n")
# An open sheet with one triangle wound the wrong way, and a zero-area triangle.
with open("bad_winding.obj", "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 4 3\nf 1 2 5\n")
# One triangle, for the rotation-order test.
with open("tri.obj", "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 2 0\nf 1 2 3\n")
