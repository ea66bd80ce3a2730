#!/usr/bin/env python3
"""Distance of every node of a mesh to the CAD, measured by Gmsh's own OpenCASCADE, independently
of geode's projection code.

usage: distance_to_cad.py MESH CAD OUT.json
Writes {"nodes": n, "max": d, "max_rel": d / bbox diagonal, "worst": [x, y, z]}, where d is the
distance from each node of MESH (read by meshio) to the nearest face of CAD (gmsh.model
getClosestPoint on every surface).
"""
import json
import sys

import gmsh
import meshio
import numpy as np


def main():
    mesh, cad, out = sys.argv[1:4]
    pts = meshio.read(mesh).points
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
