#!/usr/bin/env python3
"""Distance of every node of a mesh to the CAD, measured by Gmsh's own OpenCASCADE, independently
of geode's projection code.

usage: distance_to_cad.py MESH CAD OUT.json
Measures the nodes of quads (quad, quad8) and of the boundary faces of hexes (hexahedron,
hexahedron20; VTK node order, or Exodus's for .exo/.e, whose HEX20 meshio keeps in the file's
order), mid-edge nodes included. Writes {"nodes": n, "max": d, "max_rel": d / bbox diagonal, "worst": [x, y, z]}, where d is the
distance from each node of MESH (read by meshio) to the nearest face of CAD (gmsh.model
getClosestPoint on every surface).
"""
import json
import sys

import gmsh
import meshio
import numpy as np


VTK_HEX20 = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
             (0, 4), (1, 5), (2, 6), (3, 7)]
EXODUS_HEX20 = VTK_HEX20[:4] + VTK_HEX20[8:] + VTK_HEX20[4:8]
HEX_FACES = [(0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7), (0, 3, 2, 1), (4, 5, 6, 7)]


def boundary_nodes(m, edges):
    nodes = set()
    for block in m.cells:
        c = np.asarray(block.data)
        if block.type in ("quad", "quad8"):
            nodes.update(c.reshape(-1).tolist())
        elif block.type in ("hexahedron", "hexahedron20"):
            count = {}
            for h in range(len(c)):
                for f in HEX_FACES:
                    key = tuple(sorted(c[h, list(f)]))
                    count.setdefault(key, []).append((h, f))
            for inc in count.values():
                if len(inc) != 1:
                    continue
                h, f = inc[0]
                nodes.update(c[h, list(f)].tolist())
                if block.type == "hexahedron20":
                    for k in range(4):
                        a, b = f[k], f[(k + 1) % 4]
                        e = edges.index((a, b)) if (a, b) in edges else edges.index((b, a))
                        nodes.add(int(c[h, 8 + e]))
    return sorted(nodes)


def main():
    mesh, cad, out = sys.argv[1:4]
    m = meshio.read(mesh)
    exo = mesh.endswith((".exo", ".e"))
    pts = m.points[boundary_nodes(m, EXODUS_HEX20 if exo else VTK_HEX20)]
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.occ.importShapes(cad)
    gmsh.model.occ.synchronize()
    surfaces = [t for _, t in gmsh.model.getEntities(2)]
    flat = pts.reshape(-1).tolist()
    best = np.full(len(pts), np.inf)
    for s in surfaces:
        closest, _ = gmsh.model.getClosestPoint(2, s, flat)
        d = np.linalg.norm(np.asarray(closest).reshape(-1, 3) - pts, axis=1)
        best = np.minimum(best, d)
    box = gmsh.model.getBoundingBox(-1, -1)
    diag = float(np.linalg.norm(np.array(box[3:]) - np.array(box[:3])))
    gmsh.finalize()
    i = int(np.argmax(best))
    with open(out, "w") as f:
        json.dump({"nodes": len(pts), "max": float(best[i]), "max_rel": float(best[i]) / diag,
                   "worst": pts[i].tolist(), "surfaces": len(surfaces)}, f)


if __name__ == "__main__":
    main()
