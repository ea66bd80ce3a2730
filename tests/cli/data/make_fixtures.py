#!/usr/bin/python3
"""Writes the CAD fixtures of tests/cli/bad_input_test.cpp with Gmsh's OpenCASCADE kernel:
open_shell.{brep,step} (a unit box with one face removed: 5 faces, no solid) and face_only.step
(one rectangle). Run from this folder; the outputs are committed (a few kB)."""
import gmsh

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
faces = gmsh.model.getBoundary([(3, 1)], oriented=False)
gmsh.model.occ.remove([(3, 1)])
gmsh.model.occ.remove([faces[0]])
gmsh.model.occ.synchronize()
for f in ["open_shell.brep", "open_shell.step"]:
    gmsh.write(f)
gmsh.clear()
gmsh.model.occ.addRectangle(0, 0, 0, 1, 1)
gmsh.model.occ.synchronize()
gmsh.write("face_only.step")
gmsh.finalize()
