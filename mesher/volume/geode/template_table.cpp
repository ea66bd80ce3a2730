// The transition template's tables (template.h): the 26 hexes found by bench/template_search
// (geode_template_search 1 180 1 0: bottom-fan sides, diagonal 0, all moves, no symmetry imposed;
// 141,042 states, 50 s on one core, 2026-12-13) and the embedding optimize_template_embedding
// reached from the barycentric start with its default options (min_edge 0.12, 1200 LP steps):
// minimum Verdict scaled Jacobian 0.406730869, shortest edge 0.1200 (measured; the test reproduces
// both; without the edge floor the minimum reaches 0.419 with edges of 0.001). For comparison, the
// published embedding scores 0.154 (issue 4).
#include "mesher/volume/geode/template.h"

#include <Eigen/Geometry>

#include <utility>

#include "mesher/volume/geode/template_embedding.h"

namespace geode {

const std::vector<std::array<int, 8>>& transition_template_hexes() {
  static const std::vector<std::array<int, 8>> hexes = {
      {{0, 3, 2, 1, 9, 20, 32, 30}},
      {{3, 5, 4, 2, 21, 13, 23, 33}},
      {{1, 2, 7, 6, 29, 34, 27, 19}},
      {{2, 4, 8, 7, 35, 24, 15, 26}},
      {{3, 20, 22, 21, 2, 32, 36, 33}},
      {{21, 22, 10, 13, 33, 36, 37, 23}},
      {{20, 9, 10, 22, 32, 30, 37, 36}},
      {{13, 10, 11, 14, 23, 37, 38, 25}},
      {{9, 12, 11, 10, 30, 39, 38, 37}},
      {{15, 14, 11, 12, 24, 25, 38, 39}},
      {{9, 17, 16, 12, 30, 31, 40, 39}},
      {{15, 12, 16, 18, 24, 39, 40, 41}},
      {{19, 18, 16, 17, 29, 41, 40, 31}},
      {{4, 23, 25, 24, 2, 33, 42, 35}},
      {{7, 26, 28, 27, 2, 35, 43, 34}},
      {{27, 28, 18, 19, 34, 43, 41, 29}},
      {{26, 15, 18, 28, 35, 24, 41, 43}},
      {{1, 29, 31, 30, 2, 34, 44, 32}},
      {{33, 36, 37, 23, 42, 45, 38, 25}},
      {{2, 32, 36, 33, 35, 46, 45, 42}},
      {{32, 30, 37, 36, 46, 39, 38, 45}},
      {{24, 25, 38, 39, 35, 42, 45, 46}},
      {{30, 31, 40, 39, 32, 44, 47, 46}},
      {{24, 39, 40, 41, 35, 46, 47, 43}},
      {{29, 41, 40, 31, 34, 43, 47, 44}},
      {{2, 35, 43, 34, 32, 46, 47, 44}}};
  return hexes;
}

CanonicalTemplate transition_template(int diagonal) {
  // Side inner nodes at (s, t), (0.5, t_c), (1 - s, t) of every side face; then the 16 inside.
  static const std::array<double, 3> side = {0.27792860257064056, 0.72451623073466587,
                                             0.77565938318429029};
  static const std::array<Vec3, 16> inside = {{
      {0.30410136766599427, 0.21337341542032845, 0.60085619933610834},
      {0.69590561966855702, 0.21034306986525561, 0.60269019148249325},
      {0.29076123819307181, 0.79297576978662443, 0.61240598979843575},
      {0.69595042303600341, 0.80368186322147028, 0.61119155367823563},
      {0.45810515843861627, 0.25073315794819878, 0.68574975311407649},
      {0.51679298092327952, 0.11789904569237357, 0.92854604387971529},
      {0.57857418718547393, 0.33807804752468557, 0.91865380715991396},
      {0.43496491881560218, 0.45736085665514481, 0.90860885334473152},
      {0.39610843408798518, 0.60557207071674191, 0.91780506595360456},
      {0.54854457404810353, 0.86107939698328273, 0.88918319236377663},
      {0.67026056453398175, 0.40910499878346956, 0.68209434508637523},
      {0.52275042746685918, 0.7847047811683685, 0.69358216114178273},
      {0.30706144590806722, 0.57777645155380442, 0.68234797702170757},
      {0.52406174551247164, 0.36196614543135497, 0.73879285640173864},
      {0.48323898658267639, 0.5090216999274777, 0.78232240536677822},
      {0.45781253401131744, 0.62389303402145324, 0.7586988549560717},
  }};
  CanonicalTemplate t;
  t.points = place_side_nodes(transition_template_boundary(0, SidePattern::kBottomFan).nodes, side);
  t.points.insert(t.points.end(), inside.begin(), inside.end());
  t.points = turn_to_diagonal(std::move(t.points), diagonal);
  t.hexes = transition_template_hexes();
  return t;
}

std::vector<Vec3> turn_to_diagonal(std::vector<Vec3> points, int diagonal) {
  if (diagonal == 1)
    for (Vec3& p : points) p = Vec3(1.0 - p.y(), p.x(), p.z());
  return points;
}

}  // namespace geode
