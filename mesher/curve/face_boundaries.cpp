#include "mesher/curve/face_boundaries.h"

namespace geode {

Status face_boundary(const CadQuery& cad, const CurveMesh& cm, const Nodes& nodes, Index face,
                     FaceBoundary& out) {
  out = {};
  out.face = face;
  const std::vector<FaceLoop> loops = cad.face_loops(face);
  if (loops.empty())
    return Status::Failed("face boundary: no loops known for face " + std::to_string(face));
  auto emit = [&](Index node, double t, Index curve, int side) {
    const auto uv = cad.curve_uv_on_face(curve, t, face, side);
    if (nodes.owner_dim[node] == OwnerDim::kVertex)
      out.vertex_positions.push_back(static_cast<Index>(out.loop_nodes.size()));
    out.loop_nodes.push_back(node);
    out.u.push_back(uv[0]);
    out.v.push_back(uv[1]);
  };
  for (const FaceLoop& loop : loops) {
    for (const FaceLoop::Use& use : loop.uses) {
      const Index c = use.curve;
      if (c < 0 || c >= cm.num_curves())
        return Status::Failed("face boundary: face " + std::to_string(face) + " uses curve " +
                              std::to_string(c) + " that was not meshed");
      const Index b = cm.begin(c), e = cm.end(c);
      if (e - b == 1) {  // degenerate: the pole once, at the start of the side in (u, v)
        const ParamRange r = cad.curve_range(c);
        emit(cm.nodes[b], use.reversed ? r.hi : r.lo, c, use.seam_side);
        continue;
      }
      if (!use.reversed) {
        for (Index k = b; k + 1 < e; ++k) emit(cm.nodes[k], cm.t[k], c, use.seam_side);
      } else {
        for (Index k = e - 1; k > b; --k) emit(cm.nodes[k], cm.t[k], c, use.seam_side);
      }
    }
    out.loop_offsets.push_back(static_cast<Index>(out.loop_nodes.size()));
  }
  return Status::Ok();
}

Status face_boundaries(const CadQuery& cad, const CurveMesh& cm, const Nodes& nodes,
                       std::vector<FaceBoundary>& out) {
  out.assign(cad.num_faces(), {});
  Status first = Status::Ok();
  for (Index f = 0; f < cad.num_faces(); ++f) {
    Status st = face_boundary(cad, cm, nodes, f, out[f]);
    if (!st.ok() && first.ok()) first = st;
  }
  return first;
}

}  // namespace geode
