// Association of a mesh with its CAD; see associate.h.
#include "mesher/sheet/associate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesher/core/quality.h"
#include "mesher/core/topology.h"

namespace geode {
namespace {

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

// Bounding box of the face's surface sampled over its parameter box, inflated (associate.h).
Box face_box(const CadQuery& cad, Index f, int n, double tol) {
  const auto r = cad.face_range(f);
  Box b;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = r[0].lo + (r[0].hi - r[0].lo) * i / n;
      const double v = r[1].lo + (r[1].hi - r[1].lo) * j / n;
      const Vec3 p = cad.eval_face(f, u, v).p;
      b.lo = b.lo.cwiseMin(p);
      b.hi = b.hi.cwiseMax(p);
    }
  const double pad = 0.05 * (b.hi - b.lo).norm() + tol;
  b.lo.array() -= pad;
  b.hi.array() += pad;
  return b;
}

struct Candidate {
  Index face;
  double distance, u, v;
  Vec3 p;
};

template <class F>
void parallel_nodes(Index n, const Context& ctx, const F& f) {
  tbb::task_arena arena(std::max(1, ctx.threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 64),
                      [&](const tbb::blocked_range<Index>& r) {
                        for (Index i = r.begin(); i < r.end(); ++i) f(i);
                      });
  });
}

std::vector<Index> sorted_intersection(std::vector<Index> a, std::vector<Index> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<Index> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// The CAD face of boundary quad q from its nodes' candidates.
Index quad_face_of(const CadQuery& cad, const Mesh& m, const Quad& q,
                   const std::vector<std::vector<Candidate>>& cand, const std::vector<Index>& slot,
                   bool* by_nearest) {
  std::vector<Index> common;
  for (const Candidate& c : cand[slot[q[0]]]) common.push_back(c.face);
  for (int k = 1; k < 4; ++k) {
    std::vector<Index> fk;
    for (const Candidate& c : cand[slot[q[k]]]) fk.push_back(c.face);
    common = sorted_intersection(common, fk);
  }
  Vec3 centre = Vec3::Zero();
  for (Index v : q) centre += 0.25 * m.nodes.point(v);
  *by_nearest = common.empty();
  if (common.empty())  // nearest to the nodes: every face any node is near
    for (Index v : q)
      for (const Candidate& c : cand[slot[v]]) common.push_back(c.face);
  std::sort(common.begin(), common.end());
  common.erase(std::unique(common.begin(), common.end()), common.end());
  Index best = kNone;
  double bd = std::numeric_limits<double>::max();
  for (Index f : common) {
    double d = cad.project_to_face(f, centre).distance;
    if (*by_nearest)
      for (Index v : q) d = std::max(d, cad.project_to_face(f, m.nodes.point(v)).distance);
    if (d < bd) { bd = d; best = f; }
  }
  return best;
}

struct NodeOwner {
  Owner owner;
  Vec3 p = Vec3::Zero();
  bool found = false;
};

// A node's owner and its fallbacks, tried in turn when the owner is refused (a taken vertex, or
// a snap that would make a valid hex invalid): for a vertex its nearest curve within tolerance,
// for a vertex or curve its nearest face.
struct NodeOwners {
  NodeOwner main, curve, face;
};

// Owner of a boundary node on the faces `faces` (its quads' CAD faces, ascending, distinct),
// looking at vertices, curves and faces from `lowest` on.
enum class Lowest { kVertex, kCurve, kFace };
NodeOwner boundary_owner(const CadQuery& cad, const Vec3& x, const std::vector<Index>& faces,
                         double tol, Lowest lowest = Lowest::kVertex) {
  NodeOwner r;
  if (faces.empty()) return r;
  auto try_vertex = [&](const std::vector<Index>& curves) {
    double bd = tol;
    for (Index c : curves)
      for (Index w : cad.vertices_of_curve(c)) {
        if (w == kNone) continue;
        const Vec3 p = cad.vertex_point(w);
        if ((p - x).norm() <= bd) { bd = (p - x).norm(); r = {{OwnerDim::kVertex, w, 0, 0}, p, true}; }
      }
    return r.found;
  };
  if (faces.size() >= 2 && lowest != Lowest::kFace) {
    std::vector<Index> curves;  // curves shared by at least two of the faces
    for (std::size_t a = 0; a < faces.size(); ++a)
      for (std::size_t b = a + 1; b < faces.size(); ++b)
        for (Index c : sorted_intersection(cad.curves_of_face(faces[a]), cad.curves_of_face(faces[b])))
          curves.push_back(c);
    std::sort(curves.begin(), curves.end());
    curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
    if (lowest == Lowest::kVertex && try_vertex(curves)) return r;
    double bd = std::numeric_limits<double>::max();
    for (Index c : curves) {
      const Projection p = cad.project_to_curve(c, x);
      if (p.ok && p.distance < bd) { bd = p.distance; r = {{OwnerDim::kCurve, c, p.u, 0}, p.p, true}; }
    }
    if (r.found && bd <= tol) return r;
    r.found = false;
  }
  double bd = std::numeric_limits<double>::max();
  for (Index f : faces) {
    const Projection p = cad.project_to_face(f, x);
    if (p.ok && p.distance < bd) { bd = p.distance; r = {{OwnerDim::kSurface, f, p.u, p.v}, p.p, true}; }
  }
  return r;
}

// boundary_owner() with its fallbacks (NodeOwners).
NodeOwners owner_with_fallback(const CadQuery& cad, const Vec3& x, const std::vector<Index>& faces,
                               double tol) {
  NodeOwners r;
  r.main = boundary_owner(cad, x, faces, tol);
  if (r.main.found && r.main.owner.dim == OwnerDim::kVertex) {
    r.curve = boundary_owner(cad, x, faces, tol, Lowest::kCurve);
    if (r.curve.owner.dim != OwnerDim::kCurve) r.curve.found = false;
  }
  if (r.main.found && r.main.owner.dim != OwnerDim::kSurface)
    r.face = boundary_owner(cad, x, faces, tol, Lowest::kFace);
  return r;
}

// Node -> incident hexes (CSR: hexes of node v are at[start[v] .. start[v+1])).
struct NodeHexes {
  std::vector<Index> start, at;
};

NodeHexes node_hexes(const Mesh& m) {
  NodeHexes r;
  r.start.assign(m.nodes.size() + 1, 0);
  for (const Hex& h : m.hexes)
    for (Index v : h) ++r.start[v + 1];
  for (Index v = 0; v < m.nodes.size(); ++v) r.start[v + 1] += r.start[v];
  r.at.resize(r.start.back());
  std::vector<Index> fill(r.start.begin(), r.start.end() - 1);
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (Index v : m.hexes[h]) r.at[fill[v]++] = h;
  return r;
}

// Moves node v to p unless that makes a hex around it invalid that was valid (exact test,
// quality.h); returns whether it moved.
bool guarded_move(Mesh& m, const NodeHexes& nh, Index v, const Vec3& p) {
  const Vec3 old = m.nodes.point(v);
  std::vector<char> was_valid;
  for (Index k = nh.start[v]; k < nh.start[v + 1]; ++k)
    was_valid.push_back(hex_valid_exact(m.hex_points(nh.at[k])));
  m.nodes.set_point(v, p);
  for (Index k = nh.start[v]; k < nh.start[v + 1]; ++k)
    if (was_valid[k - nh.start[v]] && !hex_valid_exact(m.hex_points(nh.at[k]))) {
      m.nodes.set_point(v, old);
      return false;
    }
  return true;
}


// Gives each boundary node its owner (associate.h): a vertex goes to the nearest node that has it
// (ties: the lower node), the others fall back to a curve or face; a node within keep_tol of its
// entity stays where it is; a snap that would make a valid hex invalid is refused and the
// fallback tried; a node no candidate fits is left unowned where it is. In node order, so the
// result does not depend on the thread count.
void apply_owners(Mesh& mesh, const CadQuery& cad, const std::vector<Index>& bnodes,
                  const std::vector<NodeOwners>& owners, const AssociateOptions& o, double ref,
                  AssociateReport& r) {
  std::vector<std::pair<double, Index>> vertex_best(cad.num_vertices(), {std::numeric_limits<double>::max(), kNone});
  for (std::size_t i = 0; i < bnodes.size(); ++i)
    if (owners[i].main.found && owners[i].main.owner.dim == OwnerDim::kVertex) {
      const double d = (owners[i].main.p - mesh.nodes.point(bnodes[i])).norm();
      auto& b = vertex_best[owners[i].main.owner.id];
      b = std::min(b, std::make_pair(d, bnodes[i]));
    }
  const NodeHexes nh = node_hexes(mesh);
  for (std::size_t i = 0; i < bnodes.size(); ++i) {
    const Index v = bnodes[i];
    const NodeOwner& w = owners[i].main;
    if (!w.found) { ++r.without_face; mesh.nodes.set_owner(v, {OwnerDim::kNone, kNone, 0, 0}); continue; }
    std::vector<std::pair<Owner, Vec3>> tries = {{w.owner, w.p}};
    for (const NodeOwner* f : {&owners[i].curve, &owners[i].face})
      if (f->found) tries.push_back({f->owner, f->p});
    bool placed = false;
    for (const auto& [owner, p] : tries) {
      if (owner.dim == OwnerDim::kVertex && vertex_best[owner.id].second != v) { ++r.vertex_taken; continue; }
      const double move = (p - mesh.nodes.point(v)).norm() / ref;
      if (move <= o.keep_tol) {
        ++r.kept;
      } else if (o.snap) {
        if (!guarded_move(mesh, nh, v, p)) { ++r.snaps_refused; continue; }
        if (move > r.max_snap) { r.max_snap = move; r.worst_node = v; }
      }
      if (owner.dim == OwnerDim::kVertex) ++r.on_vertex;
      else if (owner.dim == OwnerDim::kCurve) ++r.on_curve;
      else ++r.on_face;
      mesh.nodes.set_owner(v, owner);
      placed = true;
      break;
    }
    if (!placed) {
      ++r.left_unowned;
      if (r.first_unowned == kNone) r.first_unowned = v;
      mesh.nodes.set_owner(v, {OwnerDim::kNone, kNone, 0, 0});
    }
  }
}

}  // namespace

std::vector<Index> boundary_cad_faces(const Mesh& mesh, const std::vector<Quad>& boundary_quads) {
  auto key = [](Quad q) { std::sort(q.begin(), q.end()); return q; };
  std::vector<std::pair<Quad, Index>> known;
  for (Index i = 0; i < mesh.num_quads(); ++i)
    known.push_back({key(mesh.quads[i]), i < static_cast<Index>(mesh.quad_face.size()) ? mesh.quad_face[i] : kNone});
  std::sort(known.begin(), known.end());
  std::vector<Index> out(boundary_quads.size(), kNone);
  for (std::size_t i = 0; i < boundary_quads.size(); ++i) {
    const Quad k = key(boundary_quads[i]);
    auto it = std::lower_bound(known.begin(), known.end(), std::make_pair(k, Index(-2)));
    if (it != known.end() && it->first == k && it->second != kNone) { out[i] = it->second; continue; }
    // From the face owners of the nodes: the most frequent one.
    std::vector<Index> ids;
    for (Index v : boundary_quads[i])
      if (mesh.nodes.owner_dim[v] == OwnerDim::kSurface) ids.push_back(mesh.nodes.owner_id[v]);
    std::sort(ids.begin(), ids.end());
    Index best = kNone, count = 0;
    for (std::size_t a = 0; a < ids.size();) {
      std::size_t b = a;
      while (b < ids.size() && ids[b] == ids[a]) ++b;
      if (static_cast<Index>(b - a) > count) { count = static_cast<Index>(b - a); best = ids[a]; }
      a = b;
    }
    out[i] = best;
  }
  return out;
}

Status associate_cad(Mesh& mesh, const CadQuery& cad, const AssociateOptions& o,
                     AssociateReport* report, const Context& ctx) {
  if (mesh.num_hexes() == 0) return Status::BadInput("associate: the mesh has no hexes");
  const BoundaryFaces bf = boundary_faces(build_faces(mesh.hexes, ctx));
  double ref = o.reference_length;
  if (ref <= 0) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (Index i = 0; i < mesh.nodes.size(); ++i) { lo = lo.cwiseMin(mesh.nodes.point(i)); hi = hi.cwiseMax(mesh.nodes.point(i)); }
    ref = (hi - lo).norm();
  }
  const double tol = o.tol * ref;
  std::vector<Box> boxes(cad.num_faces());
  parallel_nodes(cad.num_faces(), ctx, [&](Index f) { boxes[f] = face_box(cad, f, o.bbox_samples, tol); });
  // Boundary nodes, numbered in node order.
  std::vector<Index> slot(mesh.nodes.size(), kNone), bnodes;
  for (const Quad& q : bf.quads)
    for (Index v : q) slot[v] = 0;
  for (Index v = 0; v < mesh.nodes.size(); ++v)
    if (slot[v] == 0) { slot[v] = static_cast<Index>(bnodes.size()); bnodes.push_back(v); }
  std::vector<std::vector<Candidate>> cand(bnodes.size());
  parallel_nodes(static_cast<Index>(bnodes.size()), ctx, [&](Index i) {
    const Vec3 x = mesh.nodes.point(bnodes[i]);
    for (Index f = 0; f < cad.num_faces(); ++f) {
      if (!boxes[f].contains(x)) continue;
      const Projection p = cad.project_to_face(f, x);
      if (p.ok && p.distance <= tol) cand[i].push_back({f, p.distance, p.u, p.v, p.p});
    }
  });
  // CAD face of each boundary quad.
  std::vector<Index> qface(bf.quads.size(), kNone);
  std::vector<char> nearest(bf.quads.size(), 0);
  parallel_nodes(static_cast<Index>(bf.quads.size()), ctx, [&](Index i) {
    bool by_nearest = false;
    qface[i] = quad_face_of(cad, mesh, bf.quads[i], cand, slot, &by_nearest);
    nearest[i] = by_nearest;
  });
  // Faces of each boundary node's quads, then its owner.
  std::vector<std::vector<Index>> nfaces(bnodes.size());
  for (std::size_t i = 0; i < bf.quads.size(); ++i)
    if (qface[i] != kNone)
      for (Index v : bf.quads[i]) nfaces[slot[v]].push_back(qface[i]);
  std::vector<NodeOwners> owners(bnodes.size());
  parallel_nodes(static_cast<Index>(bnodes.size()), ctx, [&](Index i) {
    auto& f = nfaces[i];
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    owners[i] = owner_with_fallback(cad, mesh.nodes.point(bnodes[i]), f, tol);
  });
  AssociateReport r;
  r.boundary_nodes = static_cast<Index>(bnodes.size());
  r.boundary_quads = static_cast<Index>(bf.quads.size());
  for (char c : nearest) r.quads_by_nearest += c;
  Index volume = !mesh.blocks.empty() ? mesh.blocks[0].volume : kNone;
  if (volume == kNone && cad.num_volumes() == 1) volume = 0;
  for (Block& b : mesh.blocks)
    if (b.volume == kNone && cad.num_volumes() == 1) b.volume = 0;
  for (Index v = 0; v < mesh.nodes.size(); ++v)
    if (slot[v] == kNone) mesh.nodes.set_owner(v, {OwnerDim::kVolume, volume, 0, 0});
  apply_owners(mesh, cad, bnodes, owners, o, ref, r);
  mesh.quads = bf.quads;
  mesh.quad_face = qface;
  if (report) *report = r;
  return Status::Ok();
}

}  // namespace geode
