#!/usr/bin/env python3
"""Reads second-order meshes back with meshio (and Gmsh for .msh) and checks their node order.

usage: read_order2.py OUT.json FILE...
For each file: the cell types and counts meshio sees, the Gmsh element types (for .msh), and
max_mid_error: the largest distance between a mid-edge node and the midpoint of the edge's two
corners, over all elements, with the edges taken in the order the format documents (VTK order for
everything meshio converts; meshio keeps Exodus HEX20 in the file's own order, so Exodus is checked
against the Exodus order). For straight-sided elements the error is 0 only if the order is right.
"""
import json
import sys

import meshio
import numpy as np

VTK_HEX20 = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
             (0, 4), (1, 5), (2, 6), (3, 7)]
EXODUS_HEX20 = VTK_HEX20[:4] + VTK_HEX20[8:] + VTK_HEX20[4:8]
QUAD8 = [(0, 1), (1, 2), (2, 3), (3, 0)]


def mid_error(points, cells, edges):
    c = np.asarray(cells)
    if len(c) == 0:
        return 0.0
    err = 0.0
    for i, (a, b) in enumerate(edges):
        mid = 0.5 * (points[c[:, a]] + points[c[:, b]])
        err = max(err, float(np.max(np.linalg.norm(points[c[:, len(c[0]) - len(edges) + i]] - mid, axis=1))))
    return err


def gmsh_types(path):
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    types, tags, _ = gmsh.model.mesh.getElements()
    out = {gmsh.model.mesh.getElementProperties(t)[0]: len(tg) for t, tg in zip(types, tags)}
    gmsh.finalize()
    return out


def main():
    res = {}
    for path in sys.argv[2:]:
        m = meshio.read(path)
        r = {"types": {}, "max_mid_error": 0.0}
        exo = path.endswith((".exo", ".e"))
        for block in m.cells:
            r["types"][block.type] = r["types"].get(block.type, 0) + len(block.data)
            if block.type == "hexahedron20":
                e = mid_error(m.points, block.data, EXODUS_HEX20 if exo else VTK_HEX20)
            elif block.type == "quad8":
                e = mid_error(m.points, block.data, QUAD8)
            else:
                continue
            r["max_mid_error"] = max(r["max_mid_error"], e)
        r["points"] = len(m.points)
        if path.endswith(".msh"):
            r["gmsh_types"] = gmsh_types(path)
        res[path] = r
    with open(sys.argv[1], "w") as f:
        json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
