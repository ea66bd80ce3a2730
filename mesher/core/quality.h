// Element quality and validity.
// - Scaled Jacobian of hexes and quads as defined by Verdict (Stimpson et al., SAND2007-1751).
// - A hex is *inverted* if any corner Jacobian is <= 0, and *invalid* unless the determinant of
//   its trilinear Jacobian is positive on the whole element: the exact test on the Bernstein
//   coefficients of det J (Johnen, Weill and Remacle, IMR 2017), with subdivision where the
//   coefficients are not conclusive.
#pragma once
#include <array>
#include <vector>

#include "mesher/core/context.h"
#include "mesher/core/mesh.h"

namespace geode {

double hex_scaled_jacobian(const std::array<Vec3, 8>& p);
double quad_scaled_jacobian(const std::array<Vec3, 4>& p);
// Minimum of the 8 corner Jacobian determinants (not scaled).
double hex_min_corner_jacobian(const std::array<Vec3, 8>& p);
bool hex_inverted(const std::array<Vec3, 8>& p);
// True when det J > 0 everywhere in the hex (exact, Bernstein coefficients + subdivision).
bool hex_valid_exact(const std::array<Vec3, 8>& p);
// Lower and upper bounds of det J over the hex from its 27 Bernstein coefficients (degree 2 in
// each of the three variables), without subdivision.
std::array<double, 2> hex_jacobian_bounds(const std::array<Vec3, 8>& p);
double hex_volume(const std::array<Vec3, 8>& p);

struct Stats {
  std::size_t count = 0;
  double min = 0, p1 = 0, p5 = 0, median = 0, mean = 0, max = 0;
  std::array<std::size_t, 20> histogram{};  // bins of 0.1 over [-1, 1]; bin b is [-1+0.1b, -0.9+0.1b)
  std::size_t below_0 = 0, below_02 = 0, below_03 = 0;
};
// Percentiles by nearest rank on the sorted values.
Stats compute_stats(std::vector<double> values);

struct HexQuality {
  std::vector<double> scaled_jacobian;  // per hex
  Stats sj;
  std::size_t inverted = 0;
  std::size_t invalid = 0;
  Index worst = kNone;                  // hex of the minimum scaled Jacobian
  double volume = 0.0;                  // sum of hex volumes
};
HexQuality hex_quality(const Mesh& mesh, const Context& ctx = {});

struct QuadQuality {
  std::vector<double> scaled_jacobian;  // per quad
  Stats sj;
  std::size_t inverted = 0;             // quads with a non-positive corner
  Index worst = kNone;
  double area = 0.0;
};
QuadQuality quad_quality(const Mesh& mesh, const Context& ctx = {});

}  // namespace geode
