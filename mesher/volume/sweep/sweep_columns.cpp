#include "mesher/volume/sweep/sweep_columns.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "mesher/volume/map/volume_boundary.h"

namespace geode::volume {

Status walk_column(const std::vector<Quad>& side, const QuadEdgeMap& em, std::vector<char>& used,
            Index a, Index b, std::vector<Index>& up_a, std::vector<Index>& up_b) {
  up_a = {a};
  up_b = {b};
  Index q = em.other(a, b, kNone);
  while (q != kNone) {
    if (used[q]) return Status::Failed("side quad " + std::to_string(q) + " lies in two columns");
    used[q] = 1;
    const Quad& Q = side[q];
    int k = 0;
    while (k < 4 && Q[k] != b) ++k;
    if (k == 4 || Q[(k + 1) % 4] != a)
      return Status::Failed("side quad " + std::to_string(q) + " is not oriented with the source");
    const Index c = Q[(k + 2) % 4], d = Q[(k + 3) % 4];  // above a, above b
    up_a.push_back(c);
    up_b.push_back(d);
    const Index next = em.other(c, d, q);
    a = c;
    b = d;
    q = next;
    if (up_a.size() > side.size() + 1) return Status::Failed("a side column does not end");
  }
  return Status::Ok();
}

Status sweep_columns(const std::vector<Quad>& quads, const std::vector<Index>& face, Index source,
                     Index target, SweepColumns& out) {
  out = SweepColumns{};
  std::vector<Quad> side;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    if (face[q] == source) out.source.push_back(quads[q]);
    else if (face[q] != target) side.push_back(quads[q]);
  }
  if (out.source.empty()) return Status::Failed("the source face has no quads");
  QuadEdgeMap src, em;
  if (!src.build(out.source) || !em.build(side)) return Status::Failed("non-manifold edge");
  std::vector<std::array<Index, 2>> bedges;
  std::vector<Index> nodes;
  for (const Quad& q : out.source)
    for (int e = 0; e < 4; ++e) {
      nodes.push_back(q[e]);
      if (src.find(q[e], q[(e + 1) % 4])->n == 1) bedges.push_back({q[e], q[(e + 1) % 4]});
    }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::sort(bedges.begin(), bedges.end());
  if (bedges.empty()) return Status::Failed("the source face mesh has no boundary");
  std::unordered_map<Index, Index> pos;
  for (const auto& e : bedges) pos.emplace(e[0], 0), pos.emplace(e[1], 0);
  for (auto& [n, p] : pos) out.boundary.push_back(n);
  std::sort(out.boundary.begin(), out.boundary.end());
  for (std::size_t i = 0; i < out.boundary.size(); ++i) pos[out.boundary[i]] = static_cast<Index>(i);
  for (Index n : nodes)
    if (!pos.count(n)) out.interior.push_back(n);

  std::vector<char> used(side.size(), 0);
  std::vector<std::vector<Index>> col(out.boundary.size());
  for (const auto& e : bedges) {
    std::vector<Index> ua, ub;
    Status s = walk_column(side, em, used, e[0], e[1], ua, ub);
    if (!s.ok()) return s;
    if (ua.size() < 2) return Status::Failed("source edge " + std::to_string(e[0]) + "-" +
                                             std::to_string(e[1]) + " has no side quad");
    for (int w = 0; w < 2; ++w) {
      std::vector<Index>& c = col[pos[e[w]]];
      const std::vector<Index>& u = w == 0 ? ua : ub;
      if (c.empty()) c = u;
      else if (c != u)
        return Status::Failed("the columns above source node " + std::to_string(e[w]) + " differ");
    }
    out.edges.push_back({pos[e[0]], pos[e[1]]});
  }
  out.layers = static_cast<Index>(col[0].size()) - 1;
  for (std::size_t b = 0; b < col.size(); ++b)
    if (static_cast<Index>(col[b].size()) != out.layers + 1)
      return Status::Failed("side columns have different numbers of layers (" +
                            std::to_string(out.layers) + " and " + std::to_string(col[b].size() - 1) + ")");
  for (std::size_t q = 0; q < side.size(); ++q)
    if (!used[q]) return Status::Failed("side quads outside the source's columns (" +
                                        std::to_string(std::count(used.begin(), used.end(), 0)) +
                                        " of " + std::to_string(side.size()) + ")");
  for (const auto& c : col) out.column.insert(out.column.end(), c.begin(), c.end());
  return Status::Ok();
}

}  // namespace geode::volume
