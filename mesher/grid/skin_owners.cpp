#include "mesher/grid/skin_owners.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>

#include "mesher/curve/curve_density.h"
#include "mesher/grid/cut_surface.h"
#include "mesher/volume/route/face_corners.h"

namespace geode {
namespace {

Vec3 quad_centre(const Mesh& m, const Quad& q) {
  return 0.25 * (m.nodes.point(q[0]) + m.nodes.point(q[1]) + m.nodes.point(q[2]) + m.nodes.point(q[3]));
}

// The triangles of `part` whose face is in `faces` (all when empty), as a searchable surface.
std::unique_ptr<TriangleSurface> sub_surface(const TriangulatedPart& part,
                                             const std::vector<Index>& faces,
                                             std::vector<Index>& tri_face) {
  std::vector<std::array<Index, 3>> tris;
  tri_face.clear();
  for (std::size_t t = 0; t < part.triangles.size(); ++t)
    if (faces.empty() || std::binary_search(faces.begin(), faces.end(), part.triangle_face[t])) {
      tris.push_back(part.triangles[t]);
      tri_face.push_back(part.triangle_face[t]);
    }
  if (tris.empty()) return nullptr;
  return std::make_unique<TriangleSurface>(part.points, std::move(tris));
}

struct Candidate { Owner owner; Vec3 p; double d; };

Candidate project(const CadQuery& cad, OwnerDim dim, Index id, const Vec3& x) {
  Candidate c{{dim, id, 0, 0}, x, 1e300};
  if (dim == OwnerDim::kVertex) {
    c.p = cad.vertex_point(id);
    c.d = (c.p - x).norm();
    return c;
  }
  const Projection pr = dim == OwnerDim::kCurve ? cad.project_to_curve(id, x) : cad.project_to_face(id, x);
  if (!pr.ok) return c;
  c.owner.u = pr.u;
  c.owner.v = pr.v;
  c.p = pr.p;
  c.d = pr.distance;
  return c;
}

// The curves where the faces meet at a sharp angle, and the corners of those curves (the CAD
// vertices that are a corner by sharp_corner, not every vertex of a sharp curve).
struct Sharp {
  std::vector<char> curve, vertex;
};

// The unit tangents, pointing away from `vertex`, of the ends there of the curves flagged in
// `curve` (a closed curve through it: two); a zero tangent (a curve with repeated end poles) is
// returned as zero, so that it still counts as an end.
std::vector<Vec3> tangents_from(const CadQuery& cad, const std::vector<char>& curve, Index vertex) {
  std::vector<Vec3> t;
  for (Index c : cad.curves_of_vertex(vertex)) {
    if (!curve[c]) continue;
    const auto ends = cad.vertices_of_curve(c);
    const ParamRange r = cad.curve_range(c);
    for (int e = 0; e < 2; ++e) {
      if (ends[e] != vertex) continue;
      const Vec3 d = cad.eval_curve(c, e == 0 ? r.lo : r.hi).d1;
      t.push_back(d.norm() > 0 ? Vec3((e == 0 ? 1.0 : -1.0) * d.normalized()) : Vec3::Zero());
    }
  }
  return t;
}

// Two sharp curves continue each other through a vertex when their tangents there are within this
// of opposite (degrees). Not --sharp-angle, which says how sharply two faces meet, not how sharply
// an edge turns: the vertices this rule is for are tangent joins (pump_housing: a line running into
// an arc at 180 degrees), and a turn of a few degrees more is a corner the staircase must not cut
// (Grid.RimTurningByTenDegreesIsACorner: within 30 degrees the two turn vertices went unheld).
constexpr double kContinueDeg = 5.0;

// A vertex of sharp curves is a corner to capture unless exactly two ends of sharp curves meet
// there, both with a tangent, and continue each other (kContinueDeg). Such a vertex (a line
// running on tangentially into an arc on a flat face's rim, the faces across the smooth curve
// through it tangent) is a smooth point of one sharp edge: a node held there had to be a corner of
// the staircase, and its quad on the flat face was flat at it (pump_housing: 12 of the 15 clusters
// of invalid hexes sat at such vertices, each with a pair of curves at 180 degrees and a third,
// smooth curve at 90). The curve ends are counted, not the tangents: a sharp curve with a zero end
// tangent would otherwise hide a third curve (the vertex would look like a two-curve join).
bool sharp_corner(const CadQuery& cad, const std::vector<char>& curve, Index vertex) {
  const std::vector<Vec3> t = tangents_from(cad, curve, vertex);
  if (t.empty()) return false;
  if (t.size() != 2 || !(t[0].norm() > 0 && t[1].norm() > 0)) return true;
  return -t[0].dot(t[1]) < std::cos(kContinueDeg * std::acos(-1.0) / 180.0);
}

// The faces of curve c, sorted, each once (a seam curve lists its face twice).
std::vector<Index> curve_faces(const CadQuery& cad, Index c) {
  std::vector<Index> fs = cad.faces_of_curve(c);
  std::sort(fs.begin(), fs.end());
  fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
  return fs;
}

// Per CAD curve, 1 when it is sharp: it bounds one face only or three or more, or the outward
// normals of its two faces differ by more than `deg` at one of 7 points along it (projected onto
// each face). Of `curves` only (the others stay 0).
std::vector<char> sharp_curve_flags(const CadQuery& cad, const std::vector<Index>& curves, double deg) {
  std::vector<char> sharp_curve(cad.num_curves(), 0);
  const double cos_max = std::cos(deg * std::acos(-1.0) / 180.0);
  for (Index c : curves) {
    const std::vector<Index> fs = curve_faces(cad, c);
    bool sharp = fs.size() != 2;
    const ParamRange r = cad.curve_range(c);
    for (int k = 1; k <= 7 && !sharp; ++k) {
      const Vec3 p = cad.eval_curve(c, r.lo + (r.hi - r.lo) * k / 8.0).p;
      const Projection a = cad.project_to_face(fs[0], p), b = cad.project_to_face(fs[1], p);
      if (!a.ok || !b.ok) { sharp = true; break; }
      const Vec3 na = cad.eval_face(fs[0], a.u, a.v).normal, nb = cad.eval_face(fs[1], b.u, b.v).normal;
      sharp = na.dot(nb) < cos_max;
    }
    if (sharp) sharp_curve[c] = 1;
  }
  return sharp_curve;
}

// The sharp curves (sharp_curve_flags) and the vertices that are a corner of them (sharp_corner).
Sharp sharp_entities(const CadQuery& cad, const std::vector<Index>& faces, double deg) {
  Sharp sh;
  std::vector<Index> curves, verts;
  curves_and_vertices(cad, faces, curves, verts);
  sh.curve = sharp_curve_flags(cad, curves, deg);
  sh.vertex.assign(cad.num_vertices(), 0);
  for (Index v : verts) sh.vertex[v] = sharp_corner(cad, sh.curve, v);
  return sh;
}

// The owner of a skin node at x whose quads carry the CAD faces `faces` (sorted, unique): a sharp
// vertex, else a sharp curve, else the nearest face (across a smooth curve the quads may bend
// freely, and a node on it would only make them fold, so it is not captured). Curve skip_curve is
// never taken. With `part_faces` (per part whose skin the node is on, the faces its quads of that
// part carry), a curve is taken only if it bounds a face of every one of those parts: a node of two
// parts' skins lies on both parts' boundaries.
Candidate node_owner(const CadQuery& cad, const Sharp& sh, const std::vector<Index>& faces,
                     const Vec3& x, double h, bool allow_vertex = true, Index skip_curve = kNone,
                     const std::vector<std::vector<Index>>* part_faces = nullptr) {
  const auto bounds_parts = [&](Index c) {
    if (!part_faces) return true;
    const std::vector<Index> cf = cad.faces_of_curve(c);
    for (const std::vector<Index>& pf : *part_faces)
      if (std::none_of(cf.begin(), cf.end(),
                       [&](Index f) { return std::binary_search(pf.begin(), pf.end(), f); }))
        return false;
    return true;
  };
  std::map<Index, int> curve_count, vertex_count;
  for (Index f : faces) {
    std::vector<Index> cs = cad.curves_of_face(f);
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
    std::vector<Index> vs;
    for (Index c : cs) {
      ++curve_count[c];
      for (Index v : cad.vertices_of_curve(c))
        if (v != kNone) vs.push_back(v);
    }
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    for (Index v : vs) ++vertex_count[v];
  }
  Candidate best{{}, x, 1e300};
  if (faces.size() >= 3 && allow_vertex)
    for (const auto& [v, n] : vertex_count)
      if (n >= 3 && sh.vertex[v]) {
        const Candidate c = project(cad, OwnerDim::kVertex, v, x);
        if (c.d <= h && c.d < best.d) best = c;
      }
  if (best.owner.dim != OwnerDim::kNone) return best;
  if (faces.size() >= 2)
    for (const auto& [c, n] : curve_count)
      if (n >= 2 && sh.curve[c] && c != skip_curve && bounds_parts(c)) {
        const Candidate k = project(cad, OwnerDim::kCurve, c, x);
        if (k.d < best.d) best = k;
      }
  if (best.owner.dim == OwnerDim::kCurve) {
    // A projection that ran to an end of its curve where the edge runs on into another sharp curve
    // (a vertex that is no corner, so no node holds it): the node lies past the vertex, on the
    // continuing curve, whose faces it need not carry (its quads may all be labelled with the
    // faces of the first). It takes the continuing curve where that is nearer; otherwise two such
    // nodes, one from each side, both land on the vertex: a collapsed edge.
    for (Index v : cad.vertices_of_curve(best.owner.id)) {
      if (v == kNone || sh.vertex[v] || (best.p - cad.vertex_point(v)).norm() > 1e-6 * h) continue;
      for (Index c : cad.curves_of_vertex(v))
        if (c != best.owner.id && sh.curve[c] && c != skip_curve && bounds_parts(c)) {
          const Candidate k = project(cad, OwnerDim::kCurve, c, x);
          if (k.d < best.d) best = k;
        }
    }
  }
  if (best.owner.dim != OwnerDim::kNone) return best;
  for (Index f : faces) {
    const Candidate k = project(cad, OwnerDim::kSurface, f, x);
    if (k.d < best.d) best = k;
  }
  return best;
}

// A skin quad three or four of whose edge neighbours (skin quads of the same part and kind) carry
// one other label sticks into that face's region: all its nodes would lie on the curve between
// the two, and no placement of them on the CAD leaves the quad convex. It takes that label;
// repeated until no quad changes (each change shortens the label boundary, so this ends).
void remove_label_peninsulas(std::vector<SkinQuad>& skin) {
  std::map<std::pair<Index, Index>, std::vector<std::size_t>> by_edge;
  for (std::size_t i = 0; i < skin.size(); ++i)
    for (int e = 0; e < 4; ++e) {
      const Index a = skin[i].q[e], b = skin[i].q[(e + 1) % 4];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < skin.size(); ++i) {
      std::map<Index, int> votes;
      for (int e = 0; e < 4; ++e) {
        const Index a = skin[i].q[e], b = skin[i].q[(e + 1) % 4];
        for (std::size_t j : by_edge[{std::min(a, b), std::max(a, b)}])
          if (j != i && skin[j].part == skin[i].part && skin[j].other == skin[i].other && skin[j].face != kNone)
            ++votes[skin[j].face];
      }
      for (const auto& [f, n] : votes)
        if (n >= 3 && f != skin[i].face) { skin[i].face = f; changed = true; break; }
    }
  }
}

}  // namespace

void label_skin_quads(const Mesh& mesh, const std::vector<TriangulatedPart>& parts,
                      const CadQuery& cad, const std::vector<Index>& part_volume,
                      std::vector<SkinQuad>& skin) {
  // One searchable surface per (part, other part or -1), built when first needed.
  std::map<std::pair<int, int>, std::pair<std::unique_ptr<TriangleSurface>, std::vector<Index>>> surf;
  for (SkinQuad& s : skin) {
    const auto key = std::make_pair(s.part, s.other);
    auto it = surf.find(key);
    if (it == surf.end()) {
      std::vector<Index> faces;
      if (s.other >= 0) {
        for (Index f : cad.faces_of_volume(part_volume[s.part])) {
          const std::vector<Index> g = cad.faces_of_volume(part_volume[s.other]);
          if (std::find(g.begin(), g.end(), f) != g.end()) faces.push_back(f);
        }
        std::sort(faces.begin(), faces.end());
      } else {
        // An outer quad only takes a free face of its part: a face the part shares with another
        // lies under that part's interface quads. Taking it, the side quads next to an interface
        // labelled it (as1_assembly: an L-bracket's foot sides, 1.0 above the plate's top while
        // 1.15 from their own side face), and the skin nodes a cell above the interface went onto
        // the interface's rim curve too, on top of the interface nodes: 16 duplicate nodes.
        faces = free_faces(parts, static_cast<std::size_t>(s.part));
      }
      std::vector<Index> tf;
      auto ts = sub_surface(parts[s.part], faces, tf);
      if (!ts) ts = sub_surface(parts[s.part], {}, tf);
      it = surf.emplace(key, std::make_pair(std::move(ts), std::move(tf))).first;
    }
    const SurfacePoint sp = it->second.first->closest(quad_centre(mesh, s.q));
    s.face = sp.ok ? it->second.second[sp.triangle] : kNone;
  }
  remove_label_peninsulas(skin);
}

namespace {

// True when sharp curves a and b meet at a vertex that is no corner (sharp_corner): one edge of
// the solid runs on from a into b.
bool continues(const CadQuery& cad, const Sharp& sh, Index a, Index b) {
  if (!sh.curve[a] || !sh.curve[b]) return false;
  const auto ea = cad.vertices_of_curve(a), eb = cad.vertices_of_curve(b);
  for (Index v : ea)
    if (v != kNone && !sh.vertex[v] && (v == eb[0] || v == eb[1])) return true;
  return false;
}

// True when node v lies on curve c: owned by it, by one of its end vertices, or by a curve that
// continues it through a smooth vertex (a chain of nodes round that vertex is one edge chain).
bool on_curve(const Mesh& m, const CadQuery& cad, const Sharp& sh, Index v, Index c) {
  const OwnerDim d = m.nodes.owner_dim[v];
  if (d == OwnerDim::kCurve) return m.nodes.owner_id[v] == c || continues(cad, sh, m.nodes.owner_id[v], c);
  if (d != OwnerDim::kVertex) return false;
  const auto ends = cad.vertices_of_curve(c);
  return ends[0] == m.nodes.owner_id[v] || ends[1] == m.nodes.owner_id[v];
}

// The (part, CAD face) labels of the skin quads at each skin node, sorted: the faces a node may go
// onto from a quad of that part (an interface quad is on the skin of both its parts).
using NodeLabels = std::map<Index, std::vector<std::pair<int, Index>>>;
NodeLabels node_labels(const std::vector<SkinQuad>& skin) {
  NodeLabels nl;
  for (const SkinQuad& s : skin)
    if (s.face != kNone)
      for (Index v : s.q) {
        nl[v].push_back({s.part, s.face});
        if (s.other >= 0) nl[v].push_back({s.other, s.face});
      }
  for (auto& [v, l] : nl) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return nl;
}

// Moves node b (on curve c, a corner of skin quad s whose neighbours in s are prev and next) onto
// the other face of c on s's side: a face of c, not s's, that a skin quad of s's part carries at b
// or at its neighbours in s
// (the quad then bends over the curve along its diagonal; the nearer the curve, the flatter it
// stays: screw --hexes 8000 min scaled Jacobian 0.062 at 0.3, 0.110 at 0.2, 0.193 at 0.15, 0.230
// at 0.1 and 0.05), pushed 0.1 of its quad edges into it. Where three or more faces meet at c (a
// part junction) any other face of c could be another part's: as1_assembly, a nut's bottom rim
// round a bolt, a node of the nut's bottom quad went onto the bolt's shaft below the nut, outside
// the nut, and the nut's hex there stayed inverted; the contact face, under the nut's own
// interface quads, is the one. False when s's face is not one of c's (a quad across a vertex
// where c continues another curve) or there is no such face.
bool demote(Mesh& mesh, const SkinQuad& s, Index b, Index prev, Index next, Index c,
            const CadQuery& cad, const NodeLabels& labels) {
  const std::vector<Index> fs = cad.faces_of_curve(c);
  if (std::find(fs.begin(), fs.end(), s.face) == fs.end()) return false;
  // The lowest such face at b or at its neighbours prev and next in s (curve nodes, next to both
  // sides of c), whatever the order of faces_of_curve; a face node across the diagonal may carry
  // s's face alone.
  Index other = kNone;
  for (const Index v : {b, prev, next}) {
    const auto lv = labels.find(v);
    if (lv == labels.end()) continue;
    for (const auto& [part, f] : lv->second)
      if (part == s.part && f != s.face && std::find(fs.begin(), fs.end(), f) != fs.end() &&
          (other == kNone || f < other))
        other = f;
  }
  if (other == kNone) return false;
  // Into the other face: of the two pushes along the quad's face normal, the one whose projection
  // onto the (trimmed) other face leaves the edge.
  const Vec3 p = mesh.nodes.point(b);
  const Projection ps = cad.project_to_face(s.face, p);
  if (!ps.ok) return false;
  const Vec3 n = cad.eval_face(s.face, ps.u, ps.v).normal;
  const double len = 0.1 * ((mesh.nodes.point(next) - p).norm() + (mesh.nodes.point(prev) - p).norm()) / 2;
  const Projection a1 = cad.project_to_face(other, p - len * n);
  const Projection a2 = cad.project_to_face(other, p + len * n);
  const double d1 = a1.ok ? (a1.p - p).norm() : -1, d2 = a2.ok ? (a2.p - p).norm() : -1;
  const Projection& pr = d1 >= d2 ? a1 : a2;
  if (!pr.ok) return false;
  mesh.nodes.set_point(b, pr.p);
  mesh.nodes.set_owner(b, {OwnerDim::kSurface, other, pr.u, pr.v});
  return true;
}

// A skin quad two opposite corners of which lie on one curve C while the other two lie on one face
// F of C is folded: F lies on one side of C, and the quad's two other corners are on the two
// sides of its diagonal. The one of them nearer C goes onto C's other face (demote). Found on
// gmsh_part --hexes 8000, curve 58: a face-22 node 0.116 off the curve, both hexes on it inverted.
Index demote_across_diagonal(Mesh& mesh, const SkinQuad& s, const CadQuery& cad, const Sharp& sh,
                             const NodeLabels& labels, std::vector<Index>& held) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  for (int k = 0; k < 2; ++k) {
    const Index a = s.q[k], b = s.q[k + 1], c = s.q[(k + 2) % 4], d = s.q[(k + 3) % 4];
    const Index curve = od[a] == OwnerDim::kCurve ? oi[a] : od[c] == OwnerDim::kCurve ? oi[c] : kNone;
    if (curve == kNone || !on_curve(mesh, cad, sh, a, curve) || !on_curve(mesh, cad, sh, c, curve)) continue;
    if (od[b] != OwnerDim::kSurface || od[d] != OwnerDim::kSurface || oi[b] != oi[d]) continue;
    const std::vector<Index> fs = cad.faces_of_curve(curve);
    if (std::find(fs.begin(), fs.end(), oi[b]) == fs.end()) continue;
    const Projection pb = cad.project_to_curve(curve, mesh.nodes.point(b));
    const Projection pd = cad.project_to_curve(curve, mesh.nodes.point(d));
    if (!pb.ok || !pd.ok) continue;
    const Index x = pb.distance <= pd.distance ? b : d;
    SkinQuad on_f = s;
    on_f.face = oi[b];
    if (demote(mesh, on_f, x, a, c, curve, cad, labels)) {
      held.push_back(x);
      return 1;
    }
  }
  return 0;
}

// True when CAD face f bounds the entity node v is owned by (a curve's face, or a face of one of a
// vertex's curves).
bool face_at_node(const Mesh& m, const CadQuery& cad, Index v, Index f) {
  std::vector<Index> curves;
  if (m.nodes.owner_dim[v] == OwnerDim::kCurve) curves.push_back(m.nodes.owner_id[v]);
  else if (m.nodes.owner_dim[v] == OwnerDim::kVertex) curves = cad.curves_of_vertex(m.nodes.owner_id[v]);
  for (Index c : curves) {
    const std::vector<Index> fs = cad.faces_of_curve(c);
    if (std::find(fs.begin(), fs.end(), f) != fs.end()) return true;
  }
  return false;
}

// A skin quad (a, b, c, d) whose corner at a curve or vertex node b is flat (over
// kFlatCornerDeg) while one neighbour x of b lies on a face G and the opposite corner d on another
// face F of b: x sits on G just across the curve chain from F (gmsh_part vertex 17: G the 0.225-wide
// arm of face 22, x 0.002 above the curve), and sliding on G it cannot leave the chain, so the quad
// and its pillow hex stay flat at b (scaled Jacobian -0.0003). x goes onto F, a tenth of its quad
// edges from where it was towards d, and slides there.
constexpr double kFlatCornerDeg = 170.0;
Index demote_flat_corner(Mesh& mesh, const SkinQuad& s, const CadQuery& cad, std::vector<Index>& held) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  const double cos_flat = std::cos(kFlatCornerDeg * std::acos(-1.0) / 180.0);
  for (int k = 0; k < 4; ++k) {
    const Index b = s.q[k], d = s.q[(k + 2) % 4];
    if ((od[b] != OwnerDim::kCurve && od[b] != OwnerDim::kVertex) || od[d] != OwnerDim::kSurface) continue;
    const Vec3 pb = mesh.nodes.point(b);
    const Vec3 ea = mesh.nodes.point(s.q[(k + 3) % 4]) - pb, ec = mesh.nodes.point(s.q[(k + 1) % 4]) - pb;
    if (!(ea.norm() > 0 && ec.norm() > 0) || ea.dot(ec) > cos_flat * ea.norm() * ec.norm()) continue;
    const Index f = oi[d];
    if (!face_at_node(mesh, cad, b, f)) continue;
    for (const Index x : {s.q[(k + 3) % 4], s.q[(k + 1) % 4]}) {
      if (od[x] != OwnerDim::kSurface || oi[x] == f) continue;
      const Vec3 px = mesh.nodes.point(x), to_d = mesh.nodes.point(d) - px;
      if (!(to_d.norm() > 0)) continue;
      const double len = 0.1 * (ea.norm() + ec.norm()) / 2;
      const Projection pr = cad.project_to_face(f, px + len * to_d.normalized());
      if (!pr.ok) continue;
      mesh.nodes.set_point(x, pr.p);
      mesh.nodes.set_owner(x, {OwnerDim::kSurface, f, pr.u, pr.v});
      held.push_back(x);
      return 1;
    }
  }
  return 0;
}

// The face of curve c on face g's side, where g bounds a sharp curve that continues c through a
// vertex v that is no corner (continues): the face of c that meets g along another curve of v (a
// smooth curve: the faces across it are tangent). kNone unless exactly one. A quad of g with a
// node of c between two nodes of the edge chain lies past v on that face (pump_housing --align,
// vertex 145: the circles C188 and C190 run on into each other, cylinder F46 goes on into F43
// beyond it, and an F46 quad had a C188 node flat between a C190 node and a C188 node).
Index face_across_join(const CadQuery& cad, const Sharp& sh, Index c, Index g) {
  const auto has = [](const std::vector<Index>& fs, Index f) {
    return std::find(fs.begin(), fs.end(), f) != fs.end();
  };
  const std::vector<Index> fc = cad.faces_of_curve(c);
  Index found = kNone;
  for (Index v : cad.vertices_of_curve(c)) {
    if (v == kNone || sh.vertex[v]) continue;
    for (Index c2 : cad.curves_of_vertex(v)) {
      if (c2 == c || !continues(cad, sh, c, c2) || !has(cad.faces_of_curve(c2), g)) continue;
      for (Index f : fc)
        for (Index e : cad.curves_of_vertex(v)) {
          if (e == c || e == c2) continue;
          const std::vector<Index> fe = cad.faces_of_curve(e);
          if (!has(fe, f) || !has(fe, g)) continue;
          if (found != kNone && found != f) return kNone;
          found = f;
        }
    }
  }
  return found;
}

// A skin quad with two consecutive edges on one curve is flat at their common corner: (a) a curve
// node between two nodes of its curve is moved off it; (b) at a CAD vertex whose two quad
// neighbours lie on one curve (the chain doubles back), the farther of them is. The moved nodes
// go onto the curve's other face (the quad then bends over the edge, as the neighbouring quads on
// that face expect) and are held there. In (a), a quad whose face is not one of the node's
// curve's (the chain runs on through a vertex that is no corner into a curve of the quad's face)
// is taken as on the face of that curve across the join (face_across_join). Returns the nodes
// moved.
Index demote_folded_corners(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                            const Sharp& sh, std::vector<Index>& held) {
  Index moved = 0;
  const NodeLabels labels = node_labels(skin);
  for (const SkinQuad& s : skin) {
    if (s.face == kNone) continue;
    for (int k = 0; k < 4; ++k) {
      const Index a = s.q[(k + 3) % 4], b = s.q[k], c = s.q[(k + 1) % 4];
      const auto& od = mesh.nodes.owner_dim;
      const auto& oi = mesh.nodes.owner_id;
      if (od[b] == OwnerDim::kCurve && on_curve(mesh, cad, sh, a, oi[b]) && on_curve(mesh, cad, sh, c, oi[b])) {
        // s's face is not one of b's curve's faces (the chain runs on through a smooth vertex into
        // a curve of s's face): demote as from the face of b's curve that meets s's face across
        // the join.
        SkinQuad on_side = s;
        const std::vector<Index> fb = cad.faces_of_curve(oi[b]);
        if (std::find(fb.begin(), fb.end(), s.face) == fb.end())
          on_side.face = face_across_join(cad, sh, oi[b], s.face);
        if (on_side.face != kNone && demote(mesh, on_side, b, a, c, oi[b], cad, labels)) {
          held.push_back(b);
          ++moved;
        }
      } else if (od[b] == OwnerDim::kVertex && od[a] == OwnerDim::kCurve && od[c] == OwnerDim::kCurve &&
                 oi[a] == oi[c]) {
        const Vec3 v = mesh.nodes.point(b);
        const bool far_a = (mesh.nodes.point(a) - v).norm() >= (mesh.nodes.point(c) - v).norm();
        const Index x = far_a ? a : c;
        const Index curve = oi[x];
        if (demote(mesh, s, x, b, s.q[(k + 2) % 4], curve, cad, labels)) { held.push_back(x); ++moved; }
      }
    }
    moved += demote_across_diagonal(mesh, s, cad, sh, labels, held);
  }
  return moved;
}

// A node that lost a CAD vertex to a nearer node and took one of the vertex's curves projects onto
// the curve's end, on top of the winner (a collapsed edge, no valid hex). It is slid along the
// curve, away from the vertex, to its own distance from the vertex (at least h / 2).
void away_from_vertex(const CadQuery& cad, Index vertex, const Vec3& x, double h, Candidate& c) {
  if (c.owner.dim != OwnerDim::kCurve) return;
  const Vec3 vp = cad.vertex_point(vertex);
  if ((c.p - vp).norm() > 0.25 * h) return;
  const auto ends = cad.vertices_of_curve(c.owner.id);
  if (ends[0] != vertex && ends[1] != vertex) return;
  const ParamRange r = cad.curve_range(c.owner.id);
  const bool at_lo = ends[0] == vertex && (ends[1] != vertex || std::abs(c.owner.u - r.lo) <= std::abs(c.owner.u - r.hi));
  const double want = std::max(0.5 * h, (x - vp).norm());
  // March from the end by steps of want / |d1| / 8 until the chord reaches `want`.
  double t = at_lo ? r.lo : r.hi;
  for (int k = 0; k < 64; ++k) {
    const double speed = std::max(cad.eval_curve(c.owner.id, t).d1.norm(), 1e-300);
    const double tn = std::clamp(t + (at_lo ? 1 : -1) * want / speed / 8, r.lo, r.hi);
    t = tn;
    if ((cad.eval_curve(c.owner.id, t).p - vp).norm() >= want || tn == r.lo || tn == r.hi) break;
  }
  c.owner.u = t;
  c.p = cad.eval_curve(c.owner.id, t).p;
  c.d = (c.p - x).norm();
}

}  // namespace

Index demote_flat_corners(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                          std::vector<Index>& held) {
  Index moved = 0;
  for (const SkinQuad& s : skin) moved += demote_flat_corner(mesh, s, cad, held);
  return moved;
}

void curves_and_vertices(const CadQuery& cad, const std::vector<Index>& faces,
                         std::vector<Index>& curves, std::vector<Index>& verts) {
  curves.clear();
  verts.clear();
  for (Index f : faces)
    for (Index c : cad.curves_of_face(f)) curves.push_back(c);
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  for (Index c : curves)
    for (Index v : cad.vertices_of_curve(c))
      if (v != kNone) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
}

namespace {

struct Pick {
  Index node;
  std::vector<Index> faces;
  Candidate c;
  std::vector<std::vector<Index>> part_faces;  // per part of the node's quads, their faces (sorted)
};

// Per skin node, its neighbours along the skin quads' edges (sorted, unique).
std::map<Index, std::vector<Index>> skin_neighbours(const std::vector<SkinQuad>& skin) {
  std::map<Index, std::vector<Index>> nb;
  for (const SkinQuad& s : skin)
    for (int e = 0; e < 4; ++e) {
      nb[s.q[e]].push_back(s.q[(e + 1) % 4]);
      nb[s.q[(e + 1) % 4]].push_back(s.q[e]);
    }
  for (auto& [v, list] : nb) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return nb;
}

// The skin quads a node holding CAD vertex vx needs round it: one per face of vx, two where the
// face's corner at vx is reflex (a corner or a reversal by route::face_corners' classification of
// the loop junction at vx: interior angle over 225 degrees), since no convex quad spans such a
// corner. pump_housing --align, vertex 4: the flat top F2 wraps 251 degrees round a notch's
// inner edge, and the node at the staircase's convex corner there, one top quad at it, won the
// vertex (hex -0.79); the staircase's concave corner beside it has three top quads. `reflex`, if
// given, gets the number of faces with a reflex corner at vx.
int quads_needed(const CadQuery& cad, Index vx, int* reflex = nullptr) {
  std::vector<Index> faces;
  for (Index c : cad.curves_of_vertex(vx)) {
    const auto ends = cad.vertices_of_curve(c);
    const ParamRange r = cad.curve_range(c);
    for (int e = 0; e < 2; ++e)
      if (ends[e] == vx && cad.eval_curve(c, e == 0 ? r.lo : r.hi).d1.norm() > 0)
        for (Index f : curve_faces(cad, c)) faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  int need = 0;
  for (Index f : faces) {
    ++need;
    const route::FaceCorners fc = route::face_corners(cad, f);
    bool at_reflex = false;
    for (const auto& js : fc.junctions)
      for (const route::Junction& j : js)
        at_reflex |= j.vertex == vx && (j.type == route::JunctionType::kCorner ||
                                        j.type == route::JunctionType::kReversal);
    if (!at_reflex) continue;
    ++need;
    if (reflex) ++*reflex;
  }
  return need;
}

// Of the nodes `cands` near CAD vertex vx (xs: node positions by pick), the one where the chains
// of vx's curves meet: first of those with at least as many skin neighbours as vx needs quads
// (quads_needed; neighbours equal quads round a closed fan; the quads are not counted per face),
// if any; then most neighbours that picked a curve of vx (distinct curves) or the vertex (they
// will take a curve), then the nearest to the vertex. The nearest alone may be a node beside the
// junction; the junction node then takes a curve that ends at vx and, put on it, has no room
// (untangling runs it onto the vertex: screw vertex 7, gmsh_part vertex 31).
std::size_t vertex_winner(const CadQuery& cad, Index vx, const std::vector<std::size_t>& cands,
                          const std::vector<Pick>& picks, const std::vector<Vec3>& xs,
                          const std::map<Index, std::size_t>& pick_of,
                          const std::map<Index, std::vector<Index>>& nbrs) {
  std::vector<Index> vcurves = cad.curves_of_vertex(vx);
  std::sort(vcurves.begin(), vcurves.end());
  // First a node with as many skin neighbours as vx needs quads (a total over vx's faces), only
  // where a face's corner at vx is reflex: elsewhere the old ranking stands (review A4).
  int reflex = 0;
  const std::size_t need = static_cast<std::size_t>(quads_needed(cad, vx, &reflex));
  std::size_t best = cands[0];
  int best_score = -1;
  bool best_fits = false;
  double best_d = 1e300;
  for (std::size_t k : cands) {
    std::vector<Index> seen;
    int score = 0;
    const auto nb = nbrs.find(picks[k].node);
    if (nb != nbrs.end())
      for (Index m : nb->second) {
        const auto pm = pick_of.find(m);
        if (pm == pick_of.end()) continue;
        const Owner& o = picks[pm->second].c.owner;
        if (o.dim == OwnerDim::kVertex && o.id == vx) { ++score; continue; }
        if (o.dim == OwnerDim::kCurve && std::binary_search(vcurves.begin(), vcurves.end(), o.id) &&
            std::find(seen.begin(), seen.end(), o.id) == seen.end()) {
          seen.push_back(o.id);
          ++score;
        }
      }
    const double d = (xs[k] - cad.vertex_point(vx)).norm();
    const bool fits = reflex > 0 && nb != nbrs.end() && nb->second.size() >= need;
    if ((fits && !best_fits) ||
        (fits == best_fits && (score > best_score || (score == best_score && d < best_d)))) {
      best_fits = fits;
      best_score = score;
      best_d = d;
      best = k;
    }
  }
  return best;
}

// A sharp curve shorter than a cell (its length) whose end vertices went to two nodes with no skin
// edge between them but a common neighbour has no edge of its own: the curve runs across the
// diagonal of a skin quad, which is folded whatever the improvement does (pump_housing's 2-long
// curves at vertices 72 and 88: a curve node between the two vertex nodes ended 0.05 from one). The
// common neighbour nearest one of the two vertices takes that vertex (with none, a neighbour of one
// vertex node across a quad from the other takes the other's), so the curve is one skin edge; only
// a neighbour whose quads carry all the curve's faces, or that lies on a curve of that vertex, is
// taken: a node of another face, snapped up to a cell onto the vertex, folds its other quads. The
// node that held it takes a curve or face as a loser of a vertex does (away_from_vertex), not
// the short curve itself: slid along it by at least h / 2 it would stop on the other vertex node
// or mid-curve, and the curve would not be one edge. Where it still ends within h / 4 of either
// vertex the pair is left as it is (a collapsed edge is worse than the fold).
int corner_of(const Quad& q, Index v);
std::map<Index, std::vector<std::size_t>> quads_at_nodes(const std::vector<SkinQuad>& skin);

template <class CellSize>
void pair_short_curve_ends(Mesh& mesh, const CadQuery& cad, const Sharp& sh,
                           const std::vector<SkinQuad>& skin,
                           const std::map<Index, std::vector<Index>>& nbrs,
                           const std::vector<Vec3>& xs, const std::map<Index, std::size_t>& pick_of,
                           std::vector<Pick>& picks, const CellSize& H,
                           std::map<Index, Index>& vertex_node) {
  const std::map<Index, std::vector<std::size_t>> quads_of = quads_at_nodes(skin);
  for (Index c = 0; c < static_cast<Index>(sh.curve.size()); ++c) {
    if (!sh.curve[c]) continue;
    const auto ends = cad.vertices_of_curve(c);
    if (ends[0] == kNone || ends[1] == kNone || ends[0] == ends[1]) continue;
    const auto i0 = vertex_node.find(ends[0]), i1 = vertex_node.find(ends[1]);
    if (i0 == vertex_node.end() || i1 == vertex_node.end()) continue;
    const Index n[2] = {i0->second, i1->second};
    // Shorter than a cell along the curve, not by its chord: an arc whose ends are close but whose
    // length is over a cell (a small half-circle) needs nodes of its own, and one edge would cut it.
    if (curve_density(cad, c, [](const Vec3&) { return 1.0; }).length >= std::min(H(n[0]), H(n[1]))) continue;
    const auto a0 = nbrs.find(n[0]), a1 = nbrs.find(n[1]);
    if (a0 == nbrs.end() || a1 == nbrs.end() || std::binary_search(a0->second.begin(), a0->second.end(), n[1])) continue;
    std::vector<Index> common;
    std::set_intersection(a0->second.begin(), a0->second.end(), a1->second.begin(), a1->second.end(),
                          std::back_inserter(common));
    const std::vector<Index> cf = curve_faces(cad, c);
    // (x, e): node x may take vertex ends[e]. A common neighbour may take either; with none, a
    // neighbour of one vertex node that shares two neighbours with the other may take the other's
    // vertex, which then is one edge from the first (pump_housing --align, the 2-long line C67:
    // vertex 65's node beside a C69 node across a quad from vertex 64's): opposite corners of one
    // skin quad (two common neighbours alone can be two quads apart at a staircase node).
    std::vector<std::pair<Index, int>> options;
    for (Index x : common) options.insert(options.end(), {{x, 0}, {x, 1}});
    for (int e = 0; e < 2 && common.empty(); ++e)
      for (Index x : (e == 0 ? a1 : a0)->second) {
        const auto qx = quads_of.find(x);
        if (qx == quads_of.end()) continue;
        for (std::size_t i : qx->second) {
          const int kx = corner_of(skin[i].q, x), ke = corner_of(skin[i].q, n[e]);
          if (ke < 4 && (kx + 2) % 4 == ke) {
            options.push_back({x, e});
            break;
          }
        }
      }
    Index best = kNone;
    int move = 0;
    double best_d = 1e300;
    for (const auto& [x, e] : options) {
      if (mesh.nodes.owner_dim[x] == OwnerDim::kVertex || !pick_of.count(x)) continue;
      const std::vector<Index>& xf = picks[pick_of.at(x)].faces;
      const bool carries = std::includes(xf.begin(), xf.end(), cf.begin(), cf.end());
      if (!carries) {
        if (mesh.nodes.owner_dim[x] != OwnerDim::kCurve) continue;
        const auto xe = cad.vertices_of_curve(mesh.nodes.owner_id[x]);
        if (xe[0] != ends[e] && xe[1] != ends[e]) continue;
      }
      const double d = (mesh.nodes.point(x) - cad.vertex_point(ends[e])).norm();
      if (d < best_d) {
        best_d = d;
        best = x;
        move = e;
      }
    }
    if (best == kNone) continue;
    const Index vx = ends[move], loser = n[move];
    const std::size_t k = pick_of.at(loser);
    Candidate lost =
        node_owner(cad, sh, picks[k].faces, xs[k], H(loser), false, c, &picks[k].part_faces);
    away_from_vertex(cad, vx, xs[k], H(loser), lost);
    if (lost.owner.dim == OwnerDim::kNone) continue;
    bool collapses = false;
    for (Index e : ends) collapses |= (lost.p - cad.vertex_point(e)).norm() < 0.25 * H(loser);
    if (collapses) continue;
    picks[k].c = lost;
    mesh.nodes.set_point(loser, lost.p);
    mesh.nodes.set_owner(loser, lost.owner);
    Pick& win = picks[pick_of.at(best)];
    win.c = project(cad, OwnerDim::kVertex, vx, mesh.nodes.point(best));
    mesh.nodes.set_point(best, win.c.p);
    mesh.nodes.set_owner(best, win.c.owner);
    vertex_node[vx] = best;
  }
}

// A node on a sharp curve C whose two neighbours along C are both only diagonal to it, each across
// a skin quad x b c d bent over C (c on C, b and d on C's two faces), is a staircase corner of the
// grid: C runs along the quads' diagonals instead of their edges, and where the nodes of one
// row lie on the face beside C within a fraction of their edges of it, the quad between that row
// and x is a sliver standing on edge (as1_assembly --align: the six bolt heads' top rims, curve
// 120, the quad F57 C120 F57 F57 all within 0.23 of the rim under h 3.4, its pillow hex inverted).
// C is given to that row instead: in each of the two quads the corner nearer C (within kRowNear of
// its edge to x) takes C, so that C becomes a path of skin edges (when those two corners are not
// neighbours, crossing the quad between them and x along its diagonal, if the node that joins them
// lies as near on their face); x goes onto the face of the two far corners, half way towards them.
// Returns the nodes x moved.
constexpr double kRowNear = 0.25;
// The corner of q at node v (4 when v is not a corner).
int corner_of(const Quad& q, Index v) {
  return static_cast<int>(std::find(q.begin(), q.end(), v) - q.begin());
}

// The labelled skin quads at each node (indices into skin).
std::map<Index, std::vector<std::size_t>> quads_at_nodes(const std::vector<SkinQuad>& skin) {
  std::map<Index, std::vector<std::size_t>> quads_of;
  for (std::size_t i = 0; i < skin.size(); ++i)
    if (skin[i].face != kNone)
      for (Index v : skin[i].q) quads_of[v].push_back(i);
  return quads_of;
}
Index chain_along_row(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad, const Sharp& sh,
                      const std::map<Index, std::vector<Index>>& nbrs,
                      std::vector<Index>& held) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  std::map<Index, std::vector<std::size_t>> quads_of = quads_at_nodes(skin);
  auto adjacent = [&](Index a, Index b) {
    const auto it = nbrs.find(a);
    return it != nbrs.end() && std::binary_search(it->second.begin(), it->second.end(), b);
  };
  // A face node v within kRowNear of the length of its edge to node w from curve c (pr: its
  // projection). Measured by the quad's edge, not the cell size: on a graded grid (--align) the
  // shortest edge at a node can be far below the quads' size along the curve.
  auto near_row = [&](Index v, Index w, Index c, Projection& pr) {
    if (od[v] != OwnerDim::kSurface) return false;
    pr = cad.project_to_curve(c, mesh.nodes.point(v));
    return pr.ok && pr.distance <= kRowNear * (mesh.nodes.point(v) - mesh.nodes.point(w)).norm();
  };
  Index moved = 0;
  for (const auto& [x, qs] : quads_of) {
    if (od[x] != OwnerDim::kCurve) continue;
    const Index c = oi[x];
    const auto nb = nbrs.find(x);
    if (nb == nbrs.end()) continue;
    const auto on_c = [&](Index w) { return on_curve(mesh, cad, sh, w, c); };
    if (std::any_of(nb->second.begin(), nb->second.end(), on_c)) continue;
    const std::vector<Index> fs = cad.faces_of_curve(c);
    const auto of_c = [&](Index f) { return std::find(fs.begin(), fs.end(), f) != fs.end(); };
    // The hinge quads at x: (near corner, far corner).
    std::vector<std::array<Index, 3>> hinge;  // (near corner, far corner, curve corner)
    bool sound = true;
    for (std::size_t i : qs) {
      const Quad& q = skin[i].q;
      const int k = corner_of(q, x);
      if (!on_curve(mesh, cad, sh, q[(k + 2) % 4], c)) continue;
      const Index b = q[(k + 1) % 4], d = q[(k + 3) % 4];
      if (od[b] != OwnerDim::kSurface || od[d] != OwnerDim::kSurface || oi[b] == oi[d] || !of_c(oi[b]) ||
          !of_c(oi[d])) {
        sound = false;
        break;
      }
      const Projection pb = cad.project_to_curve(c, mesh.nodes.point(b));
      const Projection pd = cad.project_to_curve(c, mesh.nodes.point(d));
      if (!pb.ok || !pd.ok) { sound = false; break; }
      const Index cq = q[(k + 2) % 4];
      hinge.push_back(pb.distance <= pd.distance ? std::array<Index, 3>{b, d, cq} : std::array<Index, 3>{d, b, cq});
    }
    if (!sound || hinge.size() != 2) continue;
    const Index y0 = hinge[0][0], y1 = hinge[1][0], far_face = oi[hinge[0][1]];
    if (oi[y0] != oi[y1] || oi[hinge[1][1]] != far_face || y0 == y1) continue;
    Projection p0, p1, pz;
    if (!near_row(y0, x, c, p0) || !near_row(y1, x, c, p1)) continue;
    if (!adjacent(y0, y1)) {
      // The common neighbour z of y0 and y1 other than x, on their face and as near C: the quad
      // x y0 z y1 at the staircase corner. z keeps its face, and C crosses that quad along its
      // diagonal y0 y1 (a hinge, which widen_hinges opens): given C too, z was the middle of
      // three curve nodes of one quad, flat at z (as1_assembly --align, the bolt heads' top rims,
      // r 7.5 under edges of 1.2 and 2.3: 167 degrees, the pillow hex's scaled Jacobian 0.22).
      const auto a0 = nbrs.find(y0), a1 = nbrs.find(y1);
      if (a0 == nbrs.end() || a1 == nbrs.end()) continue;
      std::vector<Index> common;
      std::set_intersection(a0->second.begin(), a0->second.end(), a1->second.begin(), a1->second.end(),
                            std::back_inserter(common));
      if (std::none_of(common.begin(), common.end(), [&](Index w) {
            return w != x && oi[w] == oi[y0] && near_row(w, y0, c, pz);
          }))
        continue;
    }
    // x onto the far face, half way towards the far corners.
    const Vec3 far_mid = 0.5 * (mesh.nodes.point(hinge[0][1]) + mesh.nodes.point(hinge[1][1]));
    const Projection px = cad.project_to_face(far_face, 0.5 * (mesh.nodes.point(x) + far_mid));
    if (!px.ok) continue;
    mesh.nodes.set_point(x, px.p);
    mesh.nodes.set_owner(x, {OwnerDim::kSurface, far_face, px.u, px.v});
    held.push_back(x);  // as the other nodes moved off a curve (held with --hold-demoted; review B2)
    // A hinge's curve corner may own a curve that continues C through a smooth vertex (on_curve):
    // each row node takes the nearer of C and those curves (review B2).
    std::vector<Index> row_curves{c};
    for (const auto& h : hinge)
      if (od[h[2]] == OwnerDim::kCurve && oi[h[2]] != c) row_curves.push_back(oi[h[2]]);
    for (auto [v, pr] : {std::make_pair(y0, p0), std::make_pair(y1, p1)}) {
      Index cv = c;
      for (std::size_t r = 1; r < row_curves.size(); ++r) {
        const Projection po = cad.project_to_curve(row_curves[r], mesh.nodes.point(v));
        if (po.ok && po.distance < pr.distance) { pr = po; cv = row_curves[r]; }
      }
      mesh.nodes.set_point(v, pr.p);
      mesh.nodes.set_owner(v, {OwnerDim::kCurve, cv, pr.u, 0});
      held.erase(std::remove(held.begin(), held.end(), v), held.end());  // no longer a demoted node
    }
    ++moved;
  }
  return moved;
}

// The repairs (a) and (b) of chain_from_vertex (below) round one CAD vertex node V (its labelled
// skin quads qs).
struct VertexFan {
  Mesh& mesh;
  const std::vector<SkinQuad>& skin;
  const CadQuery& cad;
  const Sharp& sh;
  const std::map<Index, std::vector<Index>>& nbrs;
  std::vector<Index>& held;
  std::map<Index, std::vector<std::size_t>> quads_of;

  bool owns(Index v, Index c) const {
    return mesh.nodes.owner_dim[v] == OwnerDim::kCurve && mesh.nodes.owner_id[v] == c;
  }
  // v is the node of the vertex at curve c's other end from V's. Meant for a curve shorter than a
  // cell whose two vertex nodes one skin edge joins (pair_short_curve_ends): it has no node of its
  // own, and that edge is its place round V (pump_housing --align: the 2-long lines C89 and C97
  // between vertex nodes 81/80 and 88/72, where each fan was otherwise left with a curve nowhere,
  // and the spoke between its two other curves stayed on the far face: 2 of the 7 invalid hexes).
  // between_curves asks it at spokes only (review A6): across a quad (a pair
  // pair_short_curve_ends left diagonal) the curve runs along the quad's diagonal, not an edge.
  // The curve's length is not checked.
  bool holds_other_end(Index v, Index V, Index c) const {
    return v != V && mesh.nodes.owner_dim[v] == OwnerDim::kVertex &&
           mesh.nodes.owner_id[v] != mesh.nodes.owner_id[V] && on_curve(mesh, cad, sh, v, c) &&
           on_curve(mesh, cad, sh, V, c);
  }
  bool in_quad_with(Index v, Index a, Index b) {
    for (std::size_t i : quads_of[v])
      if (corner_of(skin[i].q, a) < 4 && corner_of(skin[i].q, b) < 4) return true;
    return false;
  }
  // A node joined to a second vertex node is left: it belongs to that vertex's fan too (pump_housing,
  // vertices 72 and 88 two apart under h 4.6: moving a node of vertex 88's curve off it broke
  // vertex 72's fan, one hex more inverted).
  bool joins_vertex(Index v, Index V) const {
    const auto it = nbrs.find(v);
    return it != nbrs.end() && std::any_of(it->second.begin(), it->second.end(), [&](Index u) {
             return u != V && mesh.nodes.owner_dim[u] == OwnerDim::kVertex;
           });
  }
  // Moves v onto face f, half way towards the centre of quad q.
  bool to_face(Index v, Index f, const Quad& q) {
    const Projection pr = cad.project_to_face(f, 0.5 * (mesh.nodes.point(v) + quad_centre(mesh, q)));
    if (!pr.ok) return false;
    mesh.nodes.set_point(v, pr.p);
    mesh.nodes.set_owner(v, {OwnerDim::kSurface, f, pr.u, pr.v});
    held.push_back(v);
    return true;
  }
  Index across_diagonal(Index V, const std::vector<std::size_t>& qs,
                        const std::vector<Index>& vcurves);
  Index between_curves(Index V, const std::vector<std::size_t>& qs,
                       const std::vector<Index>& vcurves);
};

// Repair (a) of chain_from_vertex.
Index VertexFan::across_diagonal(Index V, const std::vector<std::size_t>& qs,
                                 const std::vector<Index>& vcurves) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  const Vec3 pv = mesh.nodes.point(V);
  const auto dist = [&](Index v) { return (mesh.nodes.point(v) - pv).norm(); };
  const auto nv = nbrs.find(V);
  Index moved = 0;
  for (const Index c : vcurves) {
    if (!sh.curve[c]) continue;
    const auto on_c = [&](Index u) { return on_curve(mesh, cad, sh, u, c); };
    if (std::any_of(nv->second.begin(), nv->second.end(), on_c)) continue;
    std::size_t best = skin.size();
    double best_d = 1e300;
    for (std::size_t i : qs) {
      const Index w = skin[i].q[(corner_of(skin[i].q, V) + 2) % 4];
      if (owns(w, c) && dist(w) < best_d) {
        best_d = dist(w);
        best = i;
      }
    }
    if (best == skin.size()) continue;
    const Quad& q = skin[best].q;
    const int k = corner_of(q, V);
    const Index w = q[(k + 2) % 4];
    const auto nw = nbrs.find(w);
    if (nw == nbrs.end() || std::any_of(nw->second.begin(), nw->second.end(), on_c) ||
        joins_vertex(w, V))
      continue;
    const std::vector<Index> fs = cad.faces_of_curve(c);
    Index b = kNone;
    Projection pb;
    for (const Index y : {q[(k + 1) % 4], q[(k + 3) % 4]}) {
      if (od[y] != OwnerDim::kSurface || std::find(fs.begin(), fs.end(), oi[y]) == fs.end())
        continue;
      const Projection pr = cad.project_to_curve(c, mesh.nodes.point(y));
      if (!pr.ok || pr.distance > kRowNear * dist(y) || (b != kNone && pr.distance >= pb.distance))
        continue;
      bool joins = false;
      for (std::size_t i : quads_of[y])
        for (Index u : skin[i].q)
          joins |= u != w && owns(u, c) && dist(u) > best_d && !in_quad_with(V, y, u);
      if (!joins) continue;
      b = y;
      pb = pr;
    }
    if (b == kNone) continue;
    if (!to_face(w, oi[b], q)) continue;
    mesh.nodes.set_point(b, pb.p);
    mesh.nodes.set_owner(b, {OwnerDim::kCurve, c, pb.u, 0});
    held.erase(std::remove(held.begin(), held.end(), b), held.end());
    ++moved;
  }
  return moved;
}

// Repair (b) of chain_from_vertex.
Index VertexFan::between_curves(Index V, const std::vector<std::size_t>& qs,
                                const std::vector<Index>& vcurves) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  Index moved = 0;
  // Round V: where each sharp curve of V meets the fan of V's quads, at a spoke (an edge of V)
  // or across a quad; a curve met more than once keeps the one place from which it goes on (a
  // node of C in the place's quads, outside V's ring); between two curves the fan lies on the
  // face these share, and a node of the ring there on another of V's faces, or at a place C left,
  // goes onto that face.
  // Only where every curve of V is sharp: across a smooth curve two faces share a sector.
  std::vector<Index> sharp_at, vfaces;
  for (Index c : vcurves)
    if (sh.curve[c]) sharp_at.push_back(c);
  for (Index c : vcurves)
    for (Index f : cad.faces_of_curve(c)) vfaces.push_back(f);
  if (sharp_at.size() < 2 || sharp_at.size() != vcurves.size()) return 0;
  std::vector<std::size_t> fan;  // quads in order round V
  std::vector<Index> spokes;     // spokes[i]: the edge of V between fan[i - 1] and fan[i]
  bool closed = false;
  for (std::size_t cur = qs[0]; fan.size() < qs.size();) {
    fan.push_back(cur);
    spokes.push_back(skin[cur].q[(corner_of(skin[cur].q, V) + 3) % 4]);
    const Index out = skin[cur].q[(corner_of(skin[cur].q, V) + 1) % 4];
    std::size_t next = skin.size(), found = 0;
    for (std::size_t i : qs)
      if (i != cur && skin[i].q[(corner_of(skin[i].q, V) + 3) % 4] == out) {
        next = i;
        ++found;
      }
    if (found != 1) break;
    if (next == fan[0]) {
      closed = true;
      break;
    }
    cur = next;
  }
  if (!closed || fan.size() != qs.size()) return 0;
  std::vector<Index> ring;
  for (std::size_t i : fan)
    for (Index v : skin[i].q) ring.push_back(v);
  std::sort(ring.begin(), ring.end());
  const auto in_ring = [&](Index v) { return std::binary_search(ring.begin(), ring.end(), v); };
  const auto goes_on = [&](Index u, Index c) {
    for (std::size_t i : quads_of[u])
      for (Index x : skin[i].q)
        if (!in_ring(x) && on_curve(mesh, cad, sh, x, c)) return true;
    return false;
  };
  // Places 2i (spoke i) and 2i + 1 (across fan[i]), with the curve met there.
  const int n = static_cast<int>(2 * fan.size());
  const auto node_at = [&](int p) {
    const Quad& q = skin[fan[p / 2]].q;
    return p % 2 ? q[(corner_of(q, V) + 2) % 4] : spokes[p / 2];
  };
  std::vector<Index> curve_at(n, kNone);
  for (int p = 0; p < n; ++p)
    for (Index c : sharp_at)
      if (owns(node_at(p), c) || (p % 2 == 0 && holds_other_end(node_at(p), V, c))) curve_at[p] = c;
  for (int p = 1; p < n; p += 2)  // across a quad one of whose sides is on the curve: no place
    if (curve_at[p] != kNone &&
        (curve_at[p - 1] == curve_at[p] || curve_at[(p + 1) % n] == curve_at[p]))
      curve_at[p] = kNone;
  std::vector<int> keep;
  std::vector<std::pair<int, Index>> left;  // places a curve left, and the curve
  bool sound = true;
  for (Index c : sharp_at) {
    std::vector<int> at_c, on;
    for (int p = 0; p < n; ++p)
      if (curve_at[p] == c) {
        at_c.push_back(p);
        if (goes_on(node_at(p), c)) on.push_back(p);
      }
    if (at_c.size() == 1) {
      keep.push_back(at_c[0]);
      continue;
    }
    if (on.size() != 1) {
      sound = false;
      break;
    }
    keep.push_back(on[0]);
    for (int p : at_c)
      if (p != on[0]) left.push_back({p, c});
  }
  if (!sound) return 0;
  std::sort(keep.begin(), keep.end());
  // The face between each two curves met in turn, each of V's faces once.
  std::vector<Index> sector(keep.size(), kNone);
  for (std::size_t m = 0; m < keep.size(); ++m) {
    std::vector<Index> f0 = cad.faces_of_curve(curve_at[keep[m]]);
    std::vector<Index> f1 = cad.faces_of_curve(curve_at[keep[(m + 1) % keep.size()]]), shared;
    std::sort(f0.begin(), f0.end());
    std::sort(f1.begin(), f1.end());
    std::set_intersection(f0.begin(), f0.end(), f1.begin(), f1.end(), std::back_inserter(shared));
    if (shared.size() == 1) sector[m] = shared[0];
  }
  std::vector<Index> distinct = sector;
  std::sort(distinct.begin(), distinct.end());
  if (std::find(sector.begin(), sector.end(), kNone) != sector.end() ||
      std::unique(distinct.begin(), distinct.end()) != distinct.end())
    return 0;
  for (std::size_t m = 0; m < keep.size(); ++m) {
    const int p0 = keep[m], p1 = keep[(m + 1) % keep.size()];
    const Index f = sector[m];
    for (int p = (p0 + 1) % n; p != p1; p = (p + 1) % n) {
      const Index y = node_at(p);
      const bool off_face = p % 2 == 0 && od[y] == OwnerDim::kSurface && oi[y] != f &&
                            std::find(vfaces.begin(), vfaces.end(), oi[y]) != vfaces.end();
      const bool was_c = std::find_if(left.begin(), left.end(),
                                      [&](const auto& l) { return l.first == p; }) != left.end();
      if ((off_face || was_c) && od[y] != OwnerDim::kVertex && !joins_vertex(y, V) &&
          to_face(y, f, skin[fan[p / 2]].q))
        ++moved;
    }
  }
  return moved;
}

// The vertex-node form of the staircase corner (chain_along_row). The skin quads round a CAD vertex
// node V should meet V's sharp curves once each, at an edge of V or across a quad bent over the
// curve, and lie between two curves on the face these share; on a grid whose planes lie on the
// vertex's planar faces (--align) the cells at V can be far smaller than their neighbours, and
// nodes of such a cell pick V's curves beside the curve's true chain: screw --align, the slot's
// corner vertices 0 and 6, where rim curves 14 and 15 each had a node 0.56 from the vertex and
// diagonal to it, the slot's bottom edges a node 0.14 from it joined to nothing further on the
// curve (the improvement slid it onto the vertex, and the hexes on its quads stayed inverted).
// Two repairs, per curve C of V:
// (a) C's node w nearest V is only diagonal to it, across a skin quad V b w d, and joined to no
//     node of C, while b lies on a face of C within kRowNear of its edge to V and shares a quad
//     with C's next node beyond w, not in one quad with V (the quad would have two edges on C):
//     b takes C, so that V b is a skin edge on C, and w goes onto b's face. Beyond b, C may go on
//     across that quad's diagonal: a curve oblique to the grid runs along quad diagonals (hinge
//     quads, which widen_hinges opens), as screw --align's curves 1 and 15 do from vertex 1 on.
//     Requiring an edge from b to that node (review A1 of session 12), or d already on b's face
//     (A2), left both curves leaving vertex 1 across diagonals there, min 0.246 -> 0.205; where
//     the fan is closed, (b) then puts the quad onto the face between V's curves (there w ends on
//     face 6 beside d);
// (b) where V's quads form one closed fan and every curve of V is sharp: each curve keeps one
//     place round V (a spoke, the spoke to the node of its other vertex for a curve under a cell,
//     or across a quad), the one from which it goes on outside V's ring where it is met more than
//     once; the fan between two kept curves lies on the face those two share (each of V's faces
//     once), and a node of it on another of V's faces (a spoke), or at a place a curve left, goes
//     onto that face.
// A vertex node, or a node joined to a second vertex node, is left alone. Moved nodes go half way
// towards the centre of the quad at V they lie in. Returns the nodes moved by (a) and (b), off a
// curve or from one face to another.
Index chain_from_vertex(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                        const Sharp& sh, const std::map<Index, std::vector<Index>>& nbrs,
                        std::vector<Index>& held) {
  VertexFan vf{mesh, skin, cad, sh, nbrs, held, quads_at_nodes(skin)};
  Index moved = 0;
  for (const auto& [V, qs] : vf.quads_of) {
    if (mesh.nodes.owner_dim[V] != OwnerDim::kVertex || nbrs.find(V) == nbrs.end()) continue;
    const std::vector<Index> vcurves = cad.curves_of_vertex(mesh.nodes.owner_id[V]);
    moved += vf.across_diagonal(V, qs, vcurves);
    moved += vf.between_curves(V, qs, vcurves);
  }
  return moved;
}

// A face node this near its curve (of the quad's mean edge) is on it: the direction from the curve
// to it is round-off (review B of session 12, finding 3).
constexpr double kOnCurve = 1e-6;
// A point of face f `want` from curve c at pc (a projection onto c), stepped across c's tangent
// within f: of the two steps, the one whose projection onto the (trimmed) face lies farther from c.
// For a face node that is a grid node's projection onto the face's trimmed rim (as1_assembly
// --align: the bolt heads' top rims, the corner z of chain_along_row's quad x y0 z y1, 0 from C).
Projection step_off_curve(const CadQuery& cad, Index c, const Projection& pc, Index f,
                          double want) {
  Projection best;
  const Projection pn = cad.project_to_face(f, pc.p);
  const Vec3 t = cad.eval_curve(c, pc.u).d1;
  if (!pn.ok || !(t.norm() > 0)) return best;
  const Vec3 across = cad.eval_face(f, pn.u, pn.v).normal.cross(t);
  if (!(across.norm() > 0)) return best;
  double best_d = 0;
  for (const double sign : {1.0, -1.0}) {
    const Projection pf = cad.project_to_face(f, pc.p + sign * want * across.normalized());
    if (!pf.ok) continue;
    const Projection back = cad.project_to_curve(c, pf.p);
    if (back.ok && back.distance > best_d) {
      best_d = back.distance;
      best = pf;
    }
  }
  return best;
}

// A skin quad c1 b c2 d bent over a sharp curve C along its diagonal c1 c2 (b and d on C's two
// faces) whose corner b or d lies within kRowNear of the quad's mean edge from C has a sliver half:
// gmsh_part --align, curve 58 (an arc in the aligned plane of face 18, slope 2 against the grid), a
// face-22 node 0.2 from the curve under edges of 2.5 and the pillow hex's scaled Jacobian 0.18,
// where the improvement left the node. That corner is moved on its face, away from C, to kRowNear
// of the mean edge (stepped across C's tangent when it lies on C: step_off_curve). Returns the
// nodes moved.
Index widen_hinges(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                   const Sharp& sh) {
  const auto& od = mesh.nodes.owner_dim;
  const auto& oi = mesh.nodes.owner_id;
  Index moved = 0;
  for (const SkinQuad& s : skin) {
    if (s.face == kNone) continue;
    for (int k = 0; k < 2; ++k) {
      const Index c1 = s.q[k], b = s.q[k + 1], c2 = s.q[(k + 2) % 4], d = s.q[(k + 3) % 4];
      const Index c = od[c1] == OwnerDim::kCurve   ? oi[c1]
                      : od[c2] == OwnerDim::kCurve ? oi[c2]
                                                   : kNone;
      if (c == kNone || !on_curve(mesh, cad, sh, c1, c) || !on_curve(mesh, cad, sh, c2, c))
        continue;
      if (od[b] != OwnerDim::kSurface || od[d] != OwnerDim::kSurface || oi[b] == oi[d]) continue;
      const std::vector<Index> fs = cad.faces_of_curve(c);
      if (std::find(fs.begin(), fs.end(), oi[b]) == fs.end() ||
          std::find(fs.begin(), fs.end(), oi[d]) == fs.end())
        continue;
      double edge = 0;
      for (int e = 0; e < 4; ++e)
        edge += 0.25 * (mesh.nodes.point(s.q[e]) - mesh.nodes.point(s.q[(e + 1) % 4])).norm();
      const double want = kRowNear * edge;
      for (const Index y : {b, d}) {
        const Vec3 p = mesh.nodes.point(y);
        const Projection pc = cad.project_to_curve(c, p);
        if (!pc.ok || pc.distance >= want) continue;
        const Projection pf =
            pc.distance > kOnCurve * edge
                ? cad.project_to_face(oi[y], pc.p + (p - pc.p) * (want / pc.distance))
                : step_off_curve(cad, c, pc, oi[y], want);
        if (!pf.ok) continue;
        mesh.nodes.set_point(y, pf.p);
        mesh.nodes.set_owner(y, {OwnerDim::kSurface, oi[y], pf.u, pf.v});
        ++moved;
      }
    }
  }
  return moved;
}

}  // namespace

namespace {

Sharp sharp_of_labels(const std::vector<SkinQuad>& skin, const CadQuery& cad,
                      double sharp_angle_deg) {
  std::vector<Index> labelled;
  for (const SkinQuad& s : skin)
    if (s.face != kNone) labelled.push_back(s.face);
  std::sort(labelled.begin(), labelled.end());
  labelled.erase(std::unique(labelled.begin(), labelled.end()), labelled.end());
  return sharp_entities(cad, labelled, sharp_angle_deg);
}

}  // namespace

Index reroute_at_vertices(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                          double sharp_angle_deg, std::vector<Index>& held) {
  return chain_from_vertex(mesh, skin, cad, sharp_of_labels(skin, cad, sharp_angle_deg),
                           skin_neighbours(skin), held);
}

Index widen_hinge_quads(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad,
                        double sharp_angle_deg) {
  return widen_hinges(mesh, skin, cad, sharp_of_labels(skin, cad, sharp_angle_deg));
}

// The curves only: feature_cells (grid_features.cpp) uses no corners, and sharp_corner evaluates
// the curve tangents at every vertex.
std::vector<char> sharp_curves(const CadQuery& cad, const std::vector<Index>& faces, double sharp_angle_deg) {
  std::vector<Index> curves, verts;
  curves_and_vertices(cad, faces, curves, verts);
  return sharp_curve_flags(cad, curves, sharp_angle_deg);
}

void own_skin_nodes(Mesh& mesh, const std::vector<SkinQuad>& skin, const CadQuery& cad, double h,
                    SkinOwnerReport& rep, double sharp_angle_deg, const std::vector<double>* node_h) {
  auto H = [&](Index node) { return node_h ? (*node_h)[node] : h; };
  std::vector<std::pair<Index, Index>> nf;  // (node, face)
  for (const SkinQuad& s : skin)
    if (s.face != kNone)
      for (Index v : s.q) nf.push_back({v, s.face});
  std::sort(nf.begin(), nf.end());
  nf.erase(std::unique(nf.begin(), nf.end()), nf.end());
  const Sharp sh = sharp_of_labels(skin, cad, sharp_angle_deg);
  std::vector<Index> all_faces;
  std::map<Index, std::vector<Index>> curve_nodes;  // curve -> nodes owning it
  std::vector<Pick> picks;
  const NodeLabels labels = node_labels(skin);
  for (std::size_t i = 0; i < nf.size();) {
    std::size_t j = i;
    Pick pk{nf[i].first, {}, {}, {}};
    while (j < nf.size() && nf[j].first == nf[i].first) pk.faces.push_back(nf[j++].second);
    all_faces.insert(all_faces.end(), pk.faces.begin(), pk.faces.end());
    const std::vector<std::pair<int, Index>>& pl = labels.at(pk.node);  // sorted by part
    for (std::size_t k = 0; k < pl.size(); ++k) {
      if (k == 0 || pl[k].first != pl[k - 1].first) pk.part_faces.emplace_back();
      pk.part_faces.back().push_back(pl[k].second);
    }
    pk.c = node_owner(cad, sh, pk.faces, mesh.nodes.point(pk.node), H(pk.node), true, kNone,
                      &pk.part_faces);
    picks.push_back(std::move(pk));
    i = j;
  }
  // One node per CAD vertex: the junction of the vertex's curve chains keeps it (vertex_winner),
  // the others take their curve or face.
  // Candidates: the nodes that picked the vertex, and the nodes within 1.5 h of it that picked one of
  // its curves (the junction of the chains may have only two faces round it).
  std::map<Index, std::vector<std::size_t>> vertex_cands;
  for (std::size_t k = 0; k < picks.size(); ++k)
    if (picks[k].c.owner.dim == OwnerDim::kVertex) vertex_cands[picks[k].c.owner.id].push_back(k);
  for (auto& [vx, cands] : vertex_cands) {
    const Vec3 vp = cad.vertex_point(vx);
    const std::vector<Index> vc = cad.curves_of_vertex(vx);
    for (std::size_t k = 0; k < picks.size(); ++k)
      if (picks[k].c.owner.dim == OwnerDim::kCurve &&
          std::find(vc.begin(), vc.end(), picks[k].c.owner.id) != vc.end() &&
          (mesh.nodes.point(picks[k].node) - vp).norm() <= 1.5 * H(picks[k].node))
        cands.push_back(k);
  }
  std::map<Index, std::size_t> pick_of;
  std::vector<Vec3> xs;
  for (std::size_t k = 0; k < picks.size(); ++k) {
    pick_of[picks[k].node] = k;
    xs.push_back(mesh.nodes.point(picks[k].node));
  }
  const std::map<Index, std::vector<Index>> nbrs = skin_neighbours(skin);
  for (const auto& [vx, cands] : vertex_cands) {
    if (cands.size() < 2) continue;
    const std::size_t win = vertex_winner(cad, vx, cands, picks, xs, pick_of, nbrs);
    if (picks[win].c.owner.dim != OwnerDim::kVertex)
      picks[win].c = project(cad, OwnerDim::kVertex, vx, mesh.nodes.point(picks[win].node));
    for (std::size_t lose : cands) {
      if (lose == win || picks[lose].c.owner.dim != OwnerDim::kVertex) continue;
      const Vec3 x = mesh.nodes.point(picks[lose].node);
      picks[lose].c = node_owner(cad, sh, picks[lose].faces, x, H(picks[lose].node), false, kNone,
                                 &picks[lose].part_faces);
      away_from_vertex(cad, vx, x, H(picks[lose].node), picks[lose].c);
    }
  }
  for (const Pick& pk : picks) {
    ++rep.nodes;
    if (pk.c.owner.dim == OwnerDim::kNone) { ++rep.projection_failures; continue; }
    mesh.nodes.set_point(pk.node, pk.c.p);
    mesh.nodes.set_owner(pk.node, pk.c.owner);
    if (pk.c.owner.dim == OwnerDim::kCurve) curve_nodes[pk.c.owner.id].push_back(pk.node);
  }
  // Sharp CAD vertices of the labelled faces that no node holds: of the nodes of its curves within
  // 1.5 h, the junction of its chains (vertex_winner).
  std::sort(all_faces.begin(), all_faces.end());
  all_faces.erase(std::unique(all_faces.begin(), all_faces.end()), all_faces.end());
  std::vector<Index> curves, verts;
  curves_and_vertices(cad, all_faces, curves, verts);
  rep.smooth_curves = static_cast<Index>(std::count_if(curves.begin(), curves.end(), [&](Index c) { return !sh.curve[c]; }));
  curves.erase(std::remove_if(curves.begin(), curves.end(), [&](Index c) { return !sh.curve[c]; }), curves.end());
  verts.erase(std::remove_if(verts.begin(), verts.end(), [&](Index v) { return !sh.vertex[v]; }), verts.end());
  std::vector<char> held(cad.num_vertices(), 0);
  for (Index v = 0; v < mesh.nodes.size(); ++v)
    if (mesh.nodes.owner_dim[v] == OwnerDim::kVertex && mesh.nodes.owner_id[v] >= 0) held[mesh.nodes.owner_id[v]] = 1;
  for (Index vx : verts) {
    if (held[vx]) continue;
    const Vec3 p = cad.vertex_point(vx);
    std::vector<std::size_t> cands;
    for (Index c : cad.curves_of_vertex(vx))
      for (Index n : curve_nodes[c])
        if (mesh.nodes.owner_dim[n] == OwnerDim::kCurve && (mesh.nodes.point(n) - p).norm() < 1.5 * H(n))
          cands.push_back(pick_of.at(n));
    if (cands.empty()) continue;
    std::sort(cands.begin(), cands.end());
    cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
    const std::size_t win = vertex_winner(cad, vx, cands, picks, xs, pick_of, nbrs);
    const Index best = picks[win].node;
    mesh.nodes.set_point(best, p);
    mesh.nodes.set_owner(best, {OwnerDim::kVertex, vx, 0, 0});
    picks[win].c = project(cad, OwnerDim::kVertex, vx, p);
    held[vx] = 1;
  }
  // The skin node holding each CAD vertex (pair_short_curve_ends keeps it up to date).
  std::map<Index, Index> vertex_node;
  for (const Pick& pk : picks)
    if (mesh.nodes.owner_dim[pk.node] == OwnerDim::kVertex) vertex_node[mesh.nodes.owner_id[pk.node]] = pk.node;
  pair_short_curve_ends(mesh, cad, sh, skin, nbrs, xs, pick_of, picks, H, vertex_node);
  // A curve node whose projection ran to the curve's end lies on the node holding that end vertex:
  // slid back along the curve (away_from_vertex).
  for (std::size_t i = 0; i < nf.size(); ++i) {
    const Index v = nf[i].first;
    if ((i > 0 && nf[i - 1].first == v) || mesh.nodes.owner_dim[v] != OwnerDim::kCurve) continue;
    for (Index end : cad.vertices_of_curve(mesh.nodes.owner_id[v])) {
      const auto it = end == kNone ? vertex_node.end() : vertex_node.find(end);
      if (it == vertex_node.end() || it->second == v) continue;
      Candidate c{mesh.nodes.owner(v), mesh.nodes.point(v), 0.0};
      away_from_vertex(cad, end, mesh.nodes.point(v), H(v), c);
      mesh.nodes.set_point(v, c.p);
      mesh.nodes.set_owner(v, c.owner);
    }
  }
  rep.demoted = demote_folded_corners(mesh, skin, cad, sh, rep.held);
  rep.rerouted = chain_along_row(mesh, skin, cad, sh, nbrs, rep.held);
  rep.rerouted_at_vertices = chain_from_vertex(mesh, skin, cad, sh, nbrs, rep.held);
  rep.widened = widen_hinges(mesh, skin, cad, sh);
  rep.vertices = static_cast<Index>(verts.size());
  for (Index vx : verts) rep.vertices_captured += held[vx];
  rep.curves = static_cast<Index>(curves.size());
  std::vector<char> owned(cad.num_curves(), 0);
  for (Index v = 0; v < mesh.nodes.size(); ++v) {
    const OwnerDim d = mesh.nodes.owner_dim[v];
    if (d == OwnerDim::kCurve) owned[mesh.nodes.owner_id[v]] = 1;
  }
  for (Index c : curves) rep.curves_captured += owned[c];
  for (std::size_t i = 0; i < nf.size(); ++i) {
    if (i > 0 && nf[i].first == nf[i - 1].first) continue;
    switch (mesh.nodes.owner_dim[nf[i].first]) {
      case OwnerDim::kVertex: ++rep.on_vertex; break;
      case OwnerDim::kCurve: ++rep.on_curve; break;
      case OwnerDim::kSurface: ++rep.on_face; break;
      default: ++rep.unowned;
    }
  }
}

}  // namespace geode
