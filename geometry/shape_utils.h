// Small OCCT helpers shared inside geometry/ (private; nothing outside geometry/ includes this).
#pragma once
#include <TopoDS_Shape.hxx>

#include <string>

namespace geode {

// Diagonal of the shape's bounding box (0 for an empty shape).
double box_diagonal(const TopoDS_Shape& s);

// Volume of a shape by BRepGProp (mm^3 when the model is in mm).
double shape_volume(const TopoDS_Shape& s);

}  // namespace geode
