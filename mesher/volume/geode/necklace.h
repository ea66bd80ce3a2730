// Filling a necklace (Leland et al. 1998, section 2.3: one hex per quad of the void boundary, one
// face on the void, the opposite face on the hex mesh, the four sides shared with other necklace
// hexes) with a template placed by the trilinear map of its canonical positions, and merging the
// template nodes of neighbouring hexes so the result is conformal.
//
// A template node is named by its trilinear weights on the host hex's global corner ids, keeping
// the non-zero ones: a node on a host face depends only on that face's four corners, one on a host
// edge on its two ends, so two hosts sharing a face give the same name to the same node whenever
// the template's side pattern is the same from both sides (true for the transition template,
// whose side pattern is mirror-symmetric).
//
// The template is given in its own frame: the unit cube with its top (the void side) at z = 1,
// split on the diagonal from canonical corner 4 to corner 6 (diagonal 0 of template.h).
#pragma once
#include <array>
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"
#include "mesher/volume/geode/template.h"

namespace geode {

// CanonicalTemplate: template.h.

struct NecklaceHex {
  Index hex = kNone;     // host hex (index into the host mesh)
  int top_side = 5;      // hex_table side facing the void
  int diagonal_from = -1;  // host-local corner (0..7) on the top side where the void diagonal
                           // starts; -1 lets fill_necklace choose (see choose_void_diagonals)
};

struct NecklaceResult {
  Mesh mesh;                                  // the filled necklace (hexes, nodes)
  std::vector<std::array<Index, 3>> void_triangles;  // host corner ids: the void-facing triangles,
                                                     // counter-clockwise seen from the void
  std::vector<Quad> void_quads;               // the template quads on the void (the diced surface)
  // Necklace hex k, template point i -> node of `mesh`: template_nodes[k * #points + i]
  // (the merged node, so shared sides give the same id from both hosts).
  std::vector<Index> template_nodes;
};

// For each necklace hex whose diagonal_from is -1, chooses the top corner with the smallest
// global node id (a rule that depends only on the void-facing quad, so it is deterministic).
void choose_void_diagonals(const Mesh& host, std::vector<NecklaceHex>& necklace);

// Maps the template into every necklace hex and merges nodes by their weights. Fails (kBadInput)
// when a host hex or side is out of range.
Status fill_necklace(const Mesh& host, const std::vector<NecklaceHex>& necklace,
                     const CanonicalTemplate& templ, NecklaceResult& out);

}  // namespace geode
