// The target edge length over the whole model: CAD-derived point sources (curvature, proximity)
// closed under a gradation limit, h(x) = clamp(min_i h_i + (g-1)|x - x_i|, h_min, H), so that
// neighbouring sizes never differ by more than the ratio g per unit of size (the Lipschitz
// closure used by Borouchaki, Hecht and Frey, "Mesh gradation control", IJNME 1998).
// Evaluated by a branch-and-bound search in a kd-tree of the sources: exact, const, thread-safe.
#pragma once
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/cad_query.h"
#include "mesher/core/status.h"
#include "mesher/surface/face_boundary.h"

namespace geode {

struct SizeOptions {
  // H, the size far from any feature (model units). When > 0 it wins over target_hexes.
  double size = 0.0;
  // N, a target hex count: H = (volume / N)^(1/3). Needs `volume`.
  double target_hexes = 0.0;
  // Total CAD volume (model units^3), only used with target_hexes (CadQuery has no volume).
  double volume = 0.0;
  // Curvature: one element spans at most this angle (degrees) of a curve or face, i.e.
  // h <= angle * radius of curvature. 0 turns curvature refinement off.
  double max_angle_deg = 25.0;
  // Proximity: a thin wall or a narrow face gets at least this many elements across (h <=
  // thickness / min_across). 0 turns it off.
  int min_across = 2;
  // Gradation g >= 1: h(x) <= h(y) + (g - 1)|x - y|.
  double gradation = 1.3;
  // Floor: h >= min_size_ratio * H, so slivers and tiny curves cannot blow the mesh up.
  double min_size_ratio = 0.05;
  // Except for a curve's curvature: its interval count is at least its turning / max_angle_deg
  // (interval_problem.cpp) at any H, so its edges are about max_angle x radius even below the
  // floor. Its curvature sources keep that size, down to this x the model's diagonal: the faces
  // around it are then graded to the edges they get (pump_housing.stp at 2H = 98.7, floor 4.9: a
  // hole of radius 3.5 with 16 edges of 1.4 sat among quads of 10 to 15, min SJ 0.12; at 2H = 790
  // quads folded). The gradation limits what this adds to ~ log(H / h) rings per feature.
  double curve_curvature_floor = 1e-3;
  // Face samples per parameter direction (curvature and wall thickness), boundary included.
  int face_samples = 7;
  // Curve polylines: at most this many points per curve.
  int max_curve_samples = 4096;
};

class SizeField {
 public:
  SizeField() = default;
  // Uniform size H everywhere.
  explicit SizeField(double H) { build({}, {}, H, H, 1.0); }
  // Sources (points with sizes); sizes are clamped to [h_min, H], sources with h >= H dropped.
  // (build_size_field passes the lowest floor, SizeSources::floor; the sources above it are
  // floored by size_sources.)
  void build(std::vector<Vec3> points, std::vector<double> sizes, double H, double h_min,
             double gradation);

  // Target edge length at p (model units). Const and thread-safe.
  double at(const Vec3& p) const;
  SizeFn fn() const { return [this](const Vec3& p) { return at(p); }; }

  double max_size() const { return H_; }
  double min_size() const { return h_min_; }
  double gradation() const { return g_; }
  Index num_sources() const { return static_cast<Index>(pts_.size()); }
  const std::vector<Vec3>& source_points() const { return pts_; }
  const std::vector<double>& source_sizes() const { return h_; }

 private:
  struct Node {
    Vec3 lo, hi;          // bounding box of the node's sources
    double h_min = 0.0;   // smallest source size below the node
    Index begin = 0, end = 0;  // source range [begin, end) in the permuted arrays
    Index left = kNone, right = kNone;
  };
  Index build_node(Index begin, Index end);

  std::vector<Vec3> pts_;
  std::vector<double> h_;
  std::vector<Node> nodes_;
  double H_ = 1.0, h_min_ = 1.0, g_ = 1.0;
};

// H from the options: `size`, else (volume / target_hexes)^(1/3); 0 when neither is usable.
double base_size(const SizeOptions& opt);

// The size field of a model: curve samples with curvature (|d1 x d2| / |d1|^3) and narrow-face
// proximity (distance to the non-adjacent curves of the same faces), face samples with principal
// curvatures and wall thickness (distance to facing faces of the same volume), all closed under
// the gradation limit. kBadInput when no base size can be derived.
Status build_size_field(const CadQuery& cad, const SizeOptions& opt, SizeField& out,
                        const Context& ctx);

}  // namespace geode
