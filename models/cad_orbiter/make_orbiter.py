#!/usr/bin/env python3
"""Writes the CAD-like science orbiter of models/cad_orbiter.yaml: smooth-shaded triangle meshes as
a CAD package exports them (OBJ with per-vertex normals `vn`, one file per part, materials by
`usemtl`), so that pixsrp's speed and refinement are measured on a mesh that no native primitive
describes. `python3 make_orbiter.py [FOLDER]` writes them into FOLDER (default: this script's own);
the outputs are committed, and the ctest entry models.cad_orbiter checks that they are what this
script writes.

Parts (metres, body frame B; +Z is the dish boresight, +Y the array side):
  bus.obj       cylinder r 0.80, z -0.80 .. 0.80, closed by flat caps          96 segments
  hga.obj       paraboloid dish, rim r 1.00 at z 1.35, vertex at z 1.10        64 x 16
  struts.obj    three closed tubes r 0.025 from the bus top to under the dish rim    24 segments
  boom.obj      closed tube r 0.03 along -Y from the bus side to y = -4.0, at z 0.2           24 segments
  magnetometer.obj  sphere r 0.10 at y = -4.12, z 0.2                                 32 x 16
  nozzle.obj    open cone below the bus, base r 0.30 at z -1.40                48 segments
  array.obj     a yoke tube and two 1.6 x 1.2 m panels (0.03 thick) on +Y, cells facing +X
"""
import math
import os

MTL = {
    "Kapton": "0.05 0.05 0.05",
    "WhitePaint": "0.9 0.9 0.9",
    "DishBack": "0.6 0.6 0.6",
    "CFRP": "0.1 0.1 0.1",
    "Niobium": "0.6 0.6 0.7",
    "Cells": "0.1 0.1 0.4",
    "PanelBack": "0.3 0.3 0.3",
}


class Mesh:
    def __init__(self):
        self.v, self.n, self.faces = [], [], []  # faces: (material, [(vi, ni), ...])

    def vertex(self, p, normal):
        self.v.append(p)
        self.n.append(normal)
        return len(self.v) - 1

    def face(self, material, corners):
        self.faces.append((material, corners))

    def write(self, path, comment):
        with open(path, "w") as f:
            f.write("# %s\n# written by make_orbiter.py; metres, body frame\nmtllib orbiter.mtl\n" % comment)
            for p in self.v:
                f.write("v %.6f %.6f %.6f\n" % p)
            for n in self.n:
                f.write("vn %.6f %.6f %.6f\n" % n)
            current = None
            for material, corners in self.faces:
                if material != current:
                    f.write("usemtl %s\n" % material)
                    current = material
                f.write("f " + " ".join("%d//%d" % (k + 1, k + 1) for k in corners) + "\n")
        return len(self.faces)


def unit(a):
    s = math.sqrt(sum(x * x for x in a))
    return tuple(x / s for x in a)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def frame(axis):
    a = unit(axis)
    helper = (1.0, 0.0, 0.0) if abs(a[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = unit(cross(a, helper))
    return a, u, cross(a, u)


def add(*vs):
    return tuple(sum(c) for c in zip(*vs))


def scale(s, v):
    return tuple(s * x for x in v)


def stitch(m, rings, material):
    """Two triangles for each quad between consecutive rings of vertices, wound outward when the
    rings run counter-clockwise about an axis pointing from the first ring to the last."""
    for k in range(len(rings) - 1):
        n = len(rings[k])
        for i in range(n):
            j = (i + 1) % n
            p, q, r, s = rings[k][i], rings[k][j], rings[k + 1][j], rings[k + 1][i]
            m.face(material, [p, q, r])
            m.face(material, [p, r, s])


def tube(m, base, top, radius, segments, stacks, material, caps):
    """A cylinder from base to top, outward, smooth sides; flat caps (their own vertices and
    normals: a sharp rim) when `caps`."""
    axis = tuple(t - b for t, b in zip(top, base))
    a, u, w = frame(axis)
    rings = []
    for k in range(stacks + 1):
        centre = add(base, scale(k / stacks, axis))
        ring = []
        for i in range(segments):
            phi = 2 * math.pi * i / segments
            radial = add(scale(math.cos(phi), u), scale(math.sin(phi), w))
            ring.append(m.vertex(add(centre, scale(radius, radial)), radial))
        rings.append(ring)
    stitch(m, rings, material)
    if caps:
        for end, centre, sign in ((0, base, -1.0), (stacks, top, 1.0)):
            n = scale(sign, a)
            c = m.vertex(centre, n)
            rim = [m.vertex(m.v[k], n) for k in rings[end]]
            for i in range(segments):
                j = (i + 1) % segments
                m.face(material, [c, rim[i], rim[j]] if sign > 0 else [c, rim[j], rim[i]])


def dish(m, vertex_z, rim_z, radius, segments, rings, front, back):
    """A paraboloid of revolution about +Z, concave side (front, `front` material) towards +Z,
    one surface whose back is `back` (faces listed once; the YAML gives the back material)."""
    depth = rim_z - vertex_z
    grid = [[m.vertex((0.0, 0.0, vertex_z), (0.0, 0.0, 1.0))]]
    for k in range(1, rings + 1):
        rho = radius * k / rings
        z = vertex_z + depth * (rho / radius) ** 2
        slope = 2 * depth * rho / radius ** 2  # dz / drho
        ring = []
        for i in range(segments):
            phi = 2 * math.pi * i / segments
            c, s = math.cos(phi), math.sin(phi)
            ring.append(m.vertex((rho * c, rho * s, z), unit((-slope * c, -slope * s, 1.0))))
        grid.append(ring)
    for i in range(segments):
        m.face(front, [grid[0][0], grid[1][i], grid[1][(i + 1) % segments]])
    for k in range(1, rings):
        for i in range(segments):
            j = (i + 1) % segments
            p, q, r, s = grid[k][i], grid[k][j], grid[k + 1][j], grid[k + 1][i]
            m.face(front, [p, s, r])
            m.face(front, [p, r, q])


def cone(m, base_z, apex_z, radius, segments, stacks, material):
    """An open cone about -Z (a nozzle): base circle at base_z, narrowing towards apex_z, outward."""
    height = apex_z - base_z
    slant = unit((1.0, 0.0, radius / height))
    rings = []
    for k in range(stacks + 1):
        f = k / stacks
        z = base_z + f * height * 0.8  # stops short of the apex, at the throat
        rho = radius * (1 - f * 0.8)
        ring = []
        for i in range(segments):
            phi = 2 * math.pi * i / segments
            c, s = math.cos(phi), math.sin(phi)
            ring.append(m.vertex((rho * c, rho * s, z), unit((slant[0] * c, slant[0] * s, slant[2]))))
        rings.append(ring)
    stitch(m, rings, material)


def sphere(m, centre, radius, segments, stacks, material):
    grid = []
    for k in range(stacks + 1):
        theta = math.pi * k / stacks
        ring = []
        for i in range(segments if 0 < k < stacks else 1):
            phi = 2 * math.pi * i / segments
            n = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
            ring.append(m.vertex(add(centre, scale(radius, n)), n))
        grid.append(ring)
    for i in range(segments):
        j = (i + 1) % segments
        m.face(material, [grid[0][0], grid[1][i], grid[1][j]])
        m.face(material, [grid[stacks][0], grid[stacks - 1][j], grid[stacks - 1][i]])
    for k in range(1, stacks - 1):
        for i in range(segments):
            j = (i + 1) % segments
            p, q, r, s = grid[k][i], grid[k][j], grid[k + 1][j], grid[k + 1][i]
            m.face(material, [p, s, r])
            m.face(material, [p, r, q])


def panel(m, y0, y1, z0, z1, thickness, cells, back):
    """A flat panel (a thin closed box) in the plane x = 0, cells facing +X, every other face
    `back`; flat-shaded (normals per face)."""
    x0, x1 = -thickness / 2, thickness / 2

    def quad(material, corners, normal):
        ids = [m.vertex(p, normal) for p in corners]
        m.face(material, [ids[0], ids[1], ids[2]])
        m.face(material, [ids[0], ids[2], ids[3]])

    quad(cells, [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1.0, 0.0, 0.0))
    quad(back, [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)], (-1.0, 0.0, 0.0))
    quad(back, [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0.0, -1.0, 0.0))
    quad(back, [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)], (0.0, 1.0, 0.0))
    quad(back, [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)], (0.0, 0.0, -1.0))
    quad(back, [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0.0, 0.0, 1.0))


def main():
    with open("orbiter.mtl", "w") as f:
        f.write("# materials of the CAD-like orbiter (names only: pixsrp maps them in the YAML)\n")
        for name, colour in MTL.items():
            f.write("newmtl %s\nKd %s\n" % (name, colour))
    total = 0
    m = Mesh()
    tube(m, (0, 0, -0.8), (0, 0, 0.8), 0.8, 96, 4, "Kapton", True)
    total += m.write("bus.obj", "bus: a closed cylinder, smooth sides")
    m = Mesh()
    dish(m, 1.10, 1.35, 1.0, 64, 16, "WhitePaint", "DishBack")
    total += m.write("hga.obj", "high-gain dish: a paraboloid, smooth")
    m = Mesh()
    for k in range(3):
        phi = 2 * math.pi * k / 3 + math.pi / 6
        c, s = math.cos(phi), math.sin(phi)
        tube(m, (0.55 * c, 0.55 * s, 0.82), (0.92 * c, 0.92 * s, 1.28), 0.025, 24, 6, "CFRP", True)
    total += m.write("struts.obj", "dish struts: three closed tubes")
    m = Mesh()
    tube(m, (0, -0.81, 0.2), (0, -4.0, 0.2), 0.03, 24, 16, "CFRP", True)
    total += m.write("boom.obj", "magnetometer boom: a closed tube")
    m = Mesh()
    sphere(m, (0, -4.12, 0.2), 0.10, 32, 16, "WhitePaint")
    total += m.write("magnetometer.obj", "magnetometer: a sphere")
    m = Mesh()
    cone(m, -1.40, -0.80, 0.30, 48, 4, "Niobium")
    total += m.write("nozzle.obj", "engine nozzle: an open cone")
    m = Mesh()
    tube(m, (0, 0.81, 0.0), (0, 1.29, 0.0), 0.04, 24, 4, "CFRP", True)
    panel(m, 1.30, 2.90, -0.60, 0.60, 0.03, "Cells", "PanelBack")
    panel(m, 2.95, 4.55, -0.60, 0.60, 0.03, "Cells", "PanelBack")
    total += m.write("array.obj", "solar array: a yoke and two panels")
    print("triangles:", total)


if __name__ == "__main__":
    import sys
    os.chdir(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
    main()
