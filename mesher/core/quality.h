// Element quality and validity.
// - Scaled Jacobian of hexes and quads as defined by Verdict (Stimpson et al., SAND2007-1751).
// - A hex is *inverted* if any corner Jacobian is <= 0, and *invalid* unless the determinant of
//   its trilinear Jacobian is positive on the whole element: the exact test on the Bernstein
//   coefficients of det J (Johnen, Weill and Remacle, IMR 2017), with subdivision where the
//   coefficients are not conclusive.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"

namespace geode {

// Verdict's hex scaled Jacobian: the minimum over the 8 corners (edge triples of
// kHexCornerNeighbours) and the centre (principal axes) of det[e1,e2,e3] / (|e1||e2||e3|), in
// [-1, 1]. A corner with an edge of length <= eps scores 0, and so does the centre when the product
// of its three axis lengths is <= (4 eps)^3 (the convention of /work/shared/tools/hexq.py; Verdict
// itself returns DBL_MAX for a zero-length edge). Without eps, eps = 1e-14 * the hex's bounding-box
// diagonal; hex_quality() uses 1e-14 * the mesh's bounding-box diagonal, as hexq.py does.
double hex_scaled_jacobian(const std::array<Vec3, 8>& p);
double hex_scaled_jacobian(const std::array<Vec3, 8>& p, double eps);
// The nine terms whose minimum is the hex scaled Jacobian (corners 0..7, then the centre), not
// clamped; for optimizers that treat the terms as separate constraints (template_embedding.h).
std::array<double, 9> hex_scaled_jacobian_terms(const std::array<Vec3, 8>& p, double eps);
// hex_scaled_jacobian(p) for optimizers that move one corner of a hex and keep the others (a
// pattern search trying many points for one node): the four corner terms that use no edge of the
// moving corner are computed once by hex_scaled_jacobian_fixed_part, and each trial recomputes
// only the other four and the centre. hex_scaled_jacobian_moved(p, f) equals hex_scaled_jacobian(p)
// bit for bit when p differs from the hex f was made from at most at corner f.corner.
struct HexSjFixedPart {
  int corner = 0;         // the moving corner
  double min_term = 0.0;  // the minimum of the four fixed corners' terms, unclamped
  double shortest = 0.0;  // the shortest edge of those corners (their degenerate-edge test)
};
HexSjFixedPart hex_scaled_jacobian_fixed_part(const std::array<Vec3, 8>& p, int corner);
double hex_scaled_jacobian_moved(const std::array<Vec3, 8>& p, const HexSjFixedPart& f);
// Verdict's quad scaled Jacobian: the minimum over the 4 corners of the corner area signed by the
// unit normal of the principal axes, divided by the two edge lengths. A corner with an edge of
// length <= eps scores 0; the whole quad scores 0 when |normal| <= eps^2 (hexq.py's convention).
double quad_scaled_jacobian(const std::array<Vec3, 4>& p);
double quad_scaled_jacobian(const std::array<Vec3, 4>& p, double eps);
// quad_scaled_jacobian() made negative (-|SJ|) when the quad's orientation, the right-hand normal of
// its principal axes (p1 - p0 + p2 - p3) x (p3 - p0 + p2 - p1), points against `normal` (the CAD
// face's): Verdict's metric signs each corner by the quad's own axes, so a quad flipped as a whole
// scores as if it were not (piattello.stp face 118: +0.00046 for a quad whose face says -0.00046).
double oriented_quad_scaled_jacobian(const std::array<Vec3, 4>& p, const Vec3& normal);
double oriented_quad_scaled_jacobian(const std::array<Vec3, 4>& p, const Vec3& normal, double eps);
// Area of the bilinear quad: |x_s x x_t| integrated by 2x2 Gauss (exact for a planar quad).
double quad_area(const std::array<Vec3, 4>& p);
// Minimum of the 8 corner Jacobian determinants (not scaled).
double hex_min_corner_jacobian(const std::array<Vec3, 8>& p);
bool hex_inverted(const std::array<Vec3, 8>& p);
// True when det J > 0 everywhere in the hex (exact, Bernstein coefficients + subdivision).
bool hex_valid_exact(const std::array<Vec3, 8>& p);
// Lower and upper bounds of det J over the hex from its 27 Bernstein coefficients (degree 2 in
// each of the three variables), without subdivision.
std::array<double, 2> hex_jacobian_bounds(const std::array<Vec3, 8>& p);
// Exact signed volume of the trilinear hex (the integral of det J, 2x2x2 Gauss, exact here).
double hex_volume(const std::array<Vec3, 8>& p);

// det J of the trilinear map at reference coordinates (xi, eta, zeta) in [0, 1]^3 (corner k of
// kHexCornerRef sits at kHexCornerRef[k]); at a corner it equals that corner's Jacobian.
double hex_jacobian_det(const std::array<Vec3, 8>& p, double xi, double eta, double zeta);
// The 27 Bernstein coefficients of det J in the tensor-product basis of degree (2, 2, 2) on
// [0, 1]^3, index i + 3 j + 9 k for B_i(xi) B_j(eta) B_k(zeta), B_0 = (1-t)^2, B_1 = 2t(1-t),
// B_2 = t^2. Corner coefficients (i, j, k in {0, 2}) are the corner Jacobians.
std::array<double, 27> hex_jacobian_bernstein(const std::array<Vec3, 8>& p);

struct ValidityOptions {
  int max_depth = 24;    // subdivisions along one path (all axes together) before giving up
  int max_boxes = 4096;  // boxes examined in total before giving up
};
struct HexValidity {
  bool valid = false;    // det J > 0 on the whole hex
  bool decided = true;   // false: a bound of ValidityOptions was hit and valid is false by policy
                         // (conservative: an element we cannot prove valid counts as invalid)
  std::array<double, 3> witness{{-1.0, -1.0, -1.0}};  // when decided and invalid: a reference
                                                      // point where det J <= 0 (a box corner)
  double witness_det = 0.0;                           // det J there
  int boxes = 0;                                      // boxes examined
};
// hex_valid_exact() with the details: all 27 coefficients > 0 proves validity; a box corner
// coefficient <= 0 is a point value and proves invalidity; otherwise the box is split in two by de
// Casteljau along the axis of greatest coefficient variation (Johnen, Weill, Remacle, IMR 2017).
HexValidity hex_validity(const std::array<Vec3, 8>& p, const ValidityOptions& options = {});

struct Stats {
  std::size_t count = 0;
  double min = 0, p1 = 0, p5 = 0, median = 0, mean = 0, max = 0;
  std::array<std::size_t, 20> histogram{};  // bins of 0.1 over [-1, 1]; bin b is [-1+0.1b, -0.9+0.1b)
  std::size_t below_0 = 0, below_02 = 0, below_03 = 0;
};
// Percentiles by linear interpolation between closest ranks on the sorted values: the q-th
// percentile is at position q/100 * (n-1) (numpy.percentile's default, as hexq.py uses).
// The histogram clips values to [-1, 1] (1 falls in the last bin); below_* count values < 0, 0.2, 0.3.
// NaN values are not expected (a NaN coordinate makes every comparison false).
Stats compute_stats(std::vector<double> values);

struct HexQuality {
  std::vector<double> scaled_jacobian;  // per hex
  Stats sj;
  std::size_t inverted = 0;             // hexes with a corner Jacobian <= 0 (hex_inverted)
  std::size_t invalid = 0;              // hexes not proven to have det J > 0 everywhere: the
                                        // inverted ones, those negative inside, and any the
                                        // subdivision bound left undecided (hex_validity)
  Index worst = kNone;                  // hex of the minimum scaled Jacobian (first on ties)
  double volume = 0.0;                  // sum of the signed hex volumes
};
// Per-hex values computed on ctx.threads workers (oneTBB), reductions in index order: the result is
// the same at any thread count. The degenerate-edge tolerance is 1e-14 * the bounding-box diagonal
// of the nodes used by hexes (hexq.py's).
HexQuality hex_quality(const Mesh& mesh, const Context& ctx = {});

struct QuadQuality {
  std::vector<double> scaled_jacobian;  // per quad
  Stats sj;
  std::size_t inverted = 0;             // quads with a non-positive corner (or, oriented,
                                        // flipped against their CAD face)
  Index worst = kNone;
  double area = 0.0;
};
QuadQuality quad_quality(const Mesh& mesh, const Context& ctx = {});
// The same, each quad's scaled Jacobian oriented (oriented_quad_scaled_jacobian()) against its CAD
// face (mesh.quad_face): the sum of the face normals at its nodes, each node's (u, v) on the face
// from its owner (owner_uv_on_face(); a node not on the face is projected). So a quad flipped
// against the face counts as inverted, as it does for the face mesher (local_mesh.h). Without
// quad_face (a mesh read from a file without it), the plain quad_quality().
QuadQuality quad_quality(const Mesh& mesh, const CadQuery& cad, const Context& ctx = {});

}  // namespace geode
