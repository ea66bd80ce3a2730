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
  Index trilinear_hexes = 0;  // necklace hexes whose template best_necklace_map placed trilinearly
};

// For each necklace hex whose diagonal_from is -1, chooses the top corner with the smallest
// global node id (a rule that depends only on the void-facing quad, so it is deterministic).
void choose_void_diagonals(const Mesh& host, std::vector<NecklaceHex>& necklace);

// The rotation fill_necklace uses for one necklace hex: canonical corner k of the template goes to
// host-local corner frame[k], canonical top (side 5) onto top_side and canonical corner 4 onto
// diagonal_from. False (frame untouched) when diagonal_from is not a corner of top_side.
bool necklace_frame(int top_side, int diagonal_from, std::array<int, 8>& frame);

// Where a top point (z = 1) of the diagonal-0 template sits once the void's tets are diced: the
// canonical top corners (4..7) whose mean is the tet dicing's node there (1 corner, 2 for an edge
// midpoint or the diagonal's, 3 for a triangle centre). Empty when the point is not on the top.
std::vector<int> template_top_parents(const Vec3& p);

// The necklace map of canonical point p into the hex with canonical corners c (c[k] = the host
// corner frame[k]): between the bilinear bottom and the top as the void sees it, the two flat
// triangles split on canonical 4-6, linearly in z. On the hex's sides it is the trilinear map
// (the top's edges are straight), so neighbours agree on their shared nodes; inside it follows
// the flat top the diced tets meet, where the trilinear map follows the bilinear top and folds
// the template's top layer under a warped top that is thin (square_duct.brep).
Vec3 necklace_point(const std::array<Vec3, 8>& c, const Vec3& p);

// The two maps a necklace hex's template can be placed by: kFlatTop is necklace_point, kTrilinear
// the trilinear map of the host hex (it follows the bilinear top). They agree on the hex's sides,
// so neighbours share their side nodes whichever each uses, and the top points go where the tet
// dicing puts them in both (the assembly places them), so only the inside nodes differ. Neither
// is better everywhere: the flat top keeps square_duct.brep's thin warped tops from folding (855 ->
// 138 invalid before smoothing at 20 k), the trilinear map gave cube_iges_faces.igs at 100 k a
// mesh that improves to min 0.300 where the flat top's stays at 0.203 (one template hex on a
// vertical cube edge).
enum class NecklaceMap { kFlatTop, kTrilinear };
Vec3 necklace_map_point(NecklaceMap map, const std::array<Vec3, 8>& c, const Vec3& p);

// The template points mapped into host hex `corners` (VTK order) by `map` through `frame`
// (necklace_frame), the top points where the tet dicing puts them (template_top_parents, as the
// assembly does); the bottom points are not projected onto the CAD.
std::vector<Vec3> map_template(const std::array<Vec3, 8>& corners, const std::array<int, 8>& frame,
                               const CanonicalTemplate& templ,
                               NecklaceMap map = NecklaceMap::kFlatTop);

// The template's hexes at mapped points p: how many fail the exact validity test (quality.h) and
// their minimum scaled Jacobian.
struct TemplateFit {
  int invalid = 0;
  double min_sj = 1.0;
};
TemplateFit template_fit(const std::vector<Vec3>& p, const CanonicalTemplate& templ);

// The map whose template fits host hex `corners` better: fewer invalid hexes, then the larger
// minimum scaled Jacobian by more than 1e-9 (kFlatTop on a tie: on a parallelepiped they agree
// but for rounding); *fit (if given) gets that map's fit.
NecklaceMap best_necklace_map(const std::array<Vec3, 8>& corners, const std::array<int, 8>& frame,
                              const CanonicalTemplate& templ, TemplateFit* fit = nullptr);

// Maps the template into every necklace hex by the better of the two maps for that hex
// (best_necklace_map; with best_fit_map false by the flat top, necklace_point, everywhere) and
// merges nodes by their weights. Fails (kBadInput) when a host hex or side is out of range.
Status fill_necklace(const Mesh& host, const std::vector<NecklaceHex>& necklace,
                     const CanonicalTemplate& templ, NecklaceResult& out, bool best_fit_map = true);

}  // namespace geode
