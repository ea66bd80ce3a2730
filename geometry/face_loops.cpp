// Face loops and pcurves from the B-rep: the CadQuery overrides that give the face mesher its
// boundary in the face's own parameter space (face_loops, curve_uv_on_face) and the vertex
// queries curve meshing needs (vertex_parameter_on_curve, curves_of_vertex).
//
// Orientation (OCCT's convention): exploring a face with its orientation composes every wire and
// edge orientation with the face's, so walking each edge in its composed orientation keeps the
// face on the left about the face's oriented normal. FaceGeom::face is oriented as bounding its
// lowest-id volume, so that normal is outward (eval_face) and `reversed` = composed REVERSED.
// A seam edge of a periodic face is used twice, once in each orientation; BRep_Tool's
// CurveOnSurface picks PCurve2 for the REVERSED use (after composing with the face), so
// seam_side 0 is the FORWARD use and seam_side 1 the REVERSED one.
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt2d.hxx>

#include <algorithm>

#include "geometry/cad_model_impl.h"

namespace geode {

namespace {

// The edges of `wire` in connection order with their composed orientations. BRepTools_WireExplorer
// needs the face for seams and closed edges; if it visits fewer edges than the wire holds (a
// non-manifold or badly ordered wire) the explorer order is used instead.
std::vector<TopoDS_Edge> ordered_edges(const TopoDS_Wire& wire, const TopoDS_Face& face) {
  std::vector<TopoDS_Edge> edges, plain;
  for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next())
    plain.push_back(TopoDS::Edge(ex.Current()));
  try {
    for (BRepTools_WireExplorer wex(wire, face); wex.More(); wex.Next())
      edges.push_back(wex.Current());
  } catch (const Standard_Failure&) {
    edges.clear();
  }
  return edges.size() == plain.size() ? edges : plain;
}

FaceLoop make_loop(const CadModel::Impl& m, const TopoDS_Wire& wire, const TopoDS_Face& face,
                   bool outer) {
  FaceLoop loop;
  loop.outer = outer;
  for (const TopoDS_Edge& e : ordered_edges(wire, face)) {
    FaceLoop::Use use;
    use.curve = m.emap.FindIndex(e) - 1;
    if (use.curve < 0) continue;
    use.reversed = e.Orientation() == TopAbs_REVERSED;
    // Internal/external edges (orientation INTERNAL/EXTERNAL) bound nothing: skip them.
    if (e.Orientation() != TopAbs_FORWARD && e.Orientation() != TopAbs_REVERSED) continue;
    use.seam_side = BRep_Tool::IsClosed(e, face) && use.reversed ? 1 : 0;
    loop.uses.push_back(use);
  }
  return loop;
}

}  // namespace

std::vector<FaceLoop> CadModel::face_loops(Index face) const {
  std::vector<FaceLoop> loops;
  if (face < 0 || face >= static_cast<Index>(impl_->fgeom.size())) return loops;
  const TopoDS_Face& f = impl_->fgeom[face].face;
  try {
    const TopoDS_Wire outer = BRepTools::OuterWire(f);
    if (!outer.IsNull()) loops.push_back(make_loop(*impl_, outer, f, true));
    for (TopExp_Explorer ex(f, TopAbs_WIRE); ex.More(); ex.Next()) {
      const TopoDS_Wire& w = TopoDS::Wire(ex.Current());
      if (!outer.IsNull() && w.IsSame(outer)) continue;
      loops.push_back(make_loop(*impl_, w, f, outer.IsNull() && loops.empty()));
    }
  } catch (const Standard_Failure&) {
    loops.clear();
  }
  loops.erase(std::remove_if(loops.begin(), loops.end(),
                             [](const FaceLoop& l) { return l.uses.empty(); }),
              loops.end());
  return loops;
}

std::array<double, 2> CadModel::curve_uv_on_face(Index curve, double t, Index face,
                                                 int seam_side) const {
  const EdgeGeom& eg = impl_->egeom.at(curve);
  const FaceGeom& fg = impl_->fgeom.at(face);
  try {
    TopoDS_Edge e = eg.edge;  // FORWARD
    if (seam_side == 1 && BRep_Tool::IsClosed(e, fg.face)) e.Orientation(TopAbs_REVERSED);
    double first = 0, last = 0;
    const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(e, fg.face, first, last);
    if (!pc.IsNull()) {
      const gp_Pnt2d uv = pc->Value(t);
      return {uv.X(), uv.Y()};
    }
  } catch (const Standard_Failure&) {
  }
  return CadQuery::curve_uv_on_face(curve, t, face, seam_side);  // no pcurve: project
}

double CadModel::vertex_parameter_on_curve(Index vertex, Index curve) const {
  const CadCurve& c = impl_->curves.at(curve);
  const EdgeGeom& eg = impl_->egeom[curve];
  // Range ends exactly: curve meshing compares against them, and a closed curve's vertex is its
  // start by the CadQuery convention.
  if (c.vertices[0] == vertex) return eg.first;
  if (c.vertices[1] == vertex) return eg.last;
  try {
    const TopoDS_Vertex& v = TopoDS::Vertex(impl_->vmap(vertex + 1));
    return BRep_Tool::Parameter(v, eg.edge);
  } catch (const Standard_Failure&) {
    return CadQuery::vertex_parameter_on_curve(vertex, curve);
  }
}

std::vector<Index> CadModel::curves_of_vertex(Index vertex) const {
  std::vector<Index> out;
  const std::vector<CadCurve>& cs = impl_->curves;
  for (Index c = 0; c < static_cast<Index>(cs.size()); ++c)
    if (cs[c].vertices[0] == vertex || cs[c].vertices[1] == vertex) out.push_back(c);
  return out;
}

}  // namespace geode
