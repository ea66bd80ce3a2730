// Sheets and chords of a hex mesh; see dual.h.
#include "mesher/sheet/dual.h"

#include <algorithm>

#include "mesher/core/hex_table.h"

namespace geode {
namespace {

// Union-find over 0..n-1 with path halving; the root of a set is its lowest element, so the
// numbering pass below sees each set first at its root.
struct DisjointSets {
  std::vector<Index> parent;
  explicit DisjointSets(Index n) : parent(n) {
    for (Index i = 0; i < n; ++i) parent[i] = i;
  }
  Index find(Index a) {
    while (parent[a] != a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) parent[b] = a;
    else parent[a] = b;
  }
};

// Numbers the sets of `ds` by their lowest element and fills the CSR of elements per set.
void number_sets(DisjointSets& ds, std::vector<Index>& set_of, std::vector<Index>& offsets,
                 std::vector<Index>& elements) {
  const Index n = static_cast<Index>(ds.parent.size());
  set_of.assign(n, kNone);
  std::vector<Index> root_id(n, kNone);
  Index count = 0;
  for (Index i = 0; i < n; ++i) {
    const Index r = ds.find(i);
    if (root_id[r] == kNone) root_id[r] = count++;
    set_of[i] = root_id[r];
  }
  offsets.assign(count + 1, 0);
  for (Index i = 0; i < n; ++i) ++offsets[set_of[i] + 1];
  for (Index s = 0; s < count; ++s) offsets[s + 1] += offsets[s];
  elements.resize(n);
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (Index i = 0; i < n; ++i) elements[fill[set_of[i]]++] = i;  // ascending within each set
}

}  // namespace

std::vector<Index> SheetSet::hexes(Index s) const {
  std::vector<Index> h;
  h.reserve(size(s));
  for (Index i = offsets[s]; i < offsets[s + 1]; ++i) {
    const Index hex = elements[i] / 3;
    if (h.empty() || h.back() != hex) h.push_back(hex);  // elements ascending: repeats adjacent
  }
  return h;
}

SheetSet extract_sheets(const Mesh& mesh, const EdgeTopology& edges) {
  const Index nh = mesh.num_hexes();
  DisjointSets ds(3 * nh);
  // First (hex, direction) element seen on each edge; later ones join it.
  std::vector<Index> first(edges.num_edges(), kNone);
  for (Index h = 0; h < nh; ++h)
    for (int e = 0; e < 12; ++e) {
      const Index id = edges.hex_edge[12 * static_cast<std::size_t>(h) + e];
      const Index el = 3 * h + kHexEdgeDirection[e];
      if (first[id] == kNone) first[id] = el;
      else ds.unite(first[id], el);
    }
  SheetSet out;
  number_sets(ds, out.hex_sheet, out.offsets, out.elements);
  out.edge_sheet.assign(edges.num_edges(), kNone);
  for (Index e = 0; e < edges.num_edges(); ++e)
    if (first[e] != kNone) out.edge_sheet[e] = out.hex_sheet[first[e]];
  return out;
}

SheetSet extract_sheets(const Mesh& mesh, const Context& ctx) {
  return extract_sheets(mesh, build_edges(mesh.hexes, ctx));
}

Index sheet_of_edge(const SheetSet& sheets, const EdgeTopology& edges, Index a, Index b) {
  const std::array<Index, 2> key{std::min(a, b), std::max(a, b)};
  auto it = std::lower_bound(edges.edges.begin(), edges.edges.end(), key);
  if (it == edges.edges.end() || *it != key) return kNone;
  return sheets.edge_sheet[it - edges.edges.begin()];
}

std::vector<Index> self_intersecting_sheets(const SheetSet& sheets) {
  std::vector<Index> out;
  const Index nh = static_cast<Index>(sheets.hex_sheet.size() / 3);
  for (Index h = 0; h < nh; ++h) {
    const Index* s = &sheets.hex_sheet[3 * static_cast<std::size_t>(h)];
    if (s[0] == s[1] || s[0] == s[2]) out.push_back(s[0]);
    if (s[1] == s[2]) out.push_back(s[1]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Index> self_touching_sheets(const SheetSet& sheets, const FaceTopology& faces) {
  std::vector<Index> out;
  for (Index f = 0; f < faces.num_faces(); ++f) {
    if (faces.num_incidences(f) != 2) continue;
    const Index i0 = faces.offsets[f], i1 = i0 + 1;
    const Index s0 = sheets.hex_sheet[3 * faces.inc_hex[i0] + kHexFaceAxis[faces.inc_side[i0]]];
    const Index s1 = sheets.hex_sheet[3 * faces.inc_hex[i1] + kHexFaceAxis[faces.inc_side[i1]]];
    if (s0 == s1) out.push_back(s0);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

ChordSet extract_boundary_chords(const Mesh& mesh, const FaceTopology& faces,
                                 const EdgeTopology& edges) {
  (void)mesh;
  ChordSet out;
  out.boundary = boundary_faces(faces);
  const Index nq = static_cast<Index>(out.boundary.quads.size());
  DisjointSets ds(2 * nq);
  std::vector<Index> first(edges.num_edges(), kNone);
  for (Index q = 0; q < nq; ++q) {
    const Index h = out.boundary.hex[q];
    const int s = out.boundary.side[q];
    for (int e = 0; e < 4; ++e) {
      const Index id = edges.hex_edge[12 * static_cast<std::size_t>(h) + kHexFaceEdges[s][e]];
      const Index el = 2 * q + (e % 2);
      if (first[id] == kNone) first[id] = el;
      else ds.unite(first[id], el);
    }
  }
  number_sets(ds, out.quad_chord, out.offsets, out.elements);
  return out;
}

}  // namespace geode
