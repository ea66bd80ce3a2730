#include "mesher/sheet/new_boundary_owner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/topology.h"
#include "mesher/core/validate.h"
#include "mesher/sheet/dice.h"
#include "mesher/sheet/refine_template.h"
#include "tests/curve/analytic_cad.h"

namespace geode {
namespace {

constexpr double kR = 10.0, kDepth = 3.0, kHeight = 4.0, kHalfAngle = 0.3;

// The lateral surface of a cylinder of radius kR about z, 0 <= z <= kHeight, split into two faces
// along x: face 0 with u in [0, pi], face 1 with u in [pi, 2 pi] (like the two halves of
// pump_housing's bolt hole, faces 50 and 51). Only the faces are used here. Projection onto a face
// is onto the trimmed face (as CadQuery asks): u is held in the face's range.
class HalfCylinders : public test::AnalyticCad {
 public:
  HalfCylinders() {
    const double pi = 0.5 * kTwoPi;
    for (int k = 0; k < 2; ++k) {
      Face f;
      f.kind = FaceKind::kCylinder;
      f.r = kR;
      f.h = kHeight;
      f.range = {ParamRange{k * pi, (k + 1) * pi}, ParamRange{0.0, kHeight}};
      faces.push_back(f);
    }
    add_volume({0, 1});
  }
  Projection project_to_face(Index f, const Vec3& p, std::optional<UV> hint) const override {
    Projection pr = AnalyticCad::project_to_face(f, p, hint);
    const ParamRange& r = faces[f].range[0];
    double u = std::fmod(pr.u + kTwoPi, kTwoPi);
    if (u < r.lo || u > r.hi) {  // the nearer end of the range, the short way round
      auto gap = [&](double e) { return std::abs(std::remainder(u - e, kTwoPi)); };
      u = gap(r.lo) <= gap(r.hi) ? r.lo : r.hi;
    }
    pr.u = u;
    pr.p = eval_face(f, pr.u, pr.v).p;
    pr.distance = (pr.p - p).norm();
    return pr;
  }
};

// One hex whose outer side lies on the cylinder across the seam y = 0 between the faces: its
// angle runs from -kHalfAngle (face 1) to +kHalfAngle (face 0), its radius from kR - kDepth to kR.
// The outer corners are owned by their faces; the quad shares no face with all its corners, and
// the midpoint of its edges across the seam is kR (1 - cos kHalfAngle) = 0.447 inside the surface.
Mesh hex_across_the_seam() {
  Mesh m;
  for (int k = 0; k < 8; ++k) {
    const double a = (kHexCornerRef[k][0] ? 1 : -1) * kHalfAngle;
    const double r = kHexCornerRef[k][1] ? kR : kR - kDepth, z = kHexCornerRef[k][2] * kHeight;
    const Index i = m.nodes.add(Vec3(r * std::cos(a), r * std::sin(a), z));
    if (kHexCornerRef[k][1]) {
      const double u = a > 0 ? a : test::AnalyticCad::kTwoPi + a;
      m.nodes.set_owner(i, {OwnerDim::kSurface, a > 0 ? 0 : 1, u, z});
    } else {
      m.nodes.set_owner(i, {OwnerDim::kVolume, 0, 0, 0});
    }
  }
  m.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  if (hex_volume(m.hex_points(0)) < 0) {
    std::swap(m.hexes[0][1], m.hexes[0][3]);
    std::swap(m.hexes[0][5], m.hexes[0][7]);
  }
  m.hex_block.push_back(0);
  Block b;
  b.id = 1;
  b.volume = 0;
  m.blocks = {b};
  return m;
}

// The nodes of the boundary quads on the outer side (all four corners at a radius above kR - 0.5:
// the chord's midpoint is at kR cos kHalfAngle = 9.55, the next layer in at about kR - 1) lie on
// the cylinder and are owned by one of its faces; returns how many such nodes there are.
std::size_t expect_outer_side_on_the_cylinder(const Mesh& out) {
  std::set<Index> outer;
  for (const Quad& q : boundary_faces(build_faces(out.hexes)).quads) {
    bool on = true;
    for (Index v : q) on = on && std::hypot(out.nodes.point(v).x(), out.nodes.point(v).y()) > kR - 0.5;
    if (on) outer.insert(q.begin(), q.end());
  }
  for (Index v : outer) {
    const Vec3 p = out.nodes.point(v);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), kR, 1e-12) << "node " << v << " at " << p.transpose();
    EXPECT_EQ(out.nodes.owner_dim[v], OwnerDim::kSurface) << "node " << v;
    EXPECT_EQ(out.nodes.owner_id[v], p.y() >= 0 ? 0 : 1) << "node " << v;
  }
  return outer.size();
}

Index count_invalid(const Mesh& m) {
  Index n = 0;
  for (Index h = 0; h < m.num_hexes(); ++h) n += !hex_valid_exact(m.hex_points(h));
  return n;
}

// The owner rule finds no common face for parents on faces 0 and 1, so it gives the volume; the
// boundary owner is then the nearest of the two faces, with that face's parameters.
TEST(NewBoundaryOwner, ParentsOnTwoFacesGoToTheNearest) {
  const HalfCylinders cad;
  const Mesh m = hex_across_the_seam();
  std::vector<OwnerParent> parents;
  for (Index v = 0; v < 8; ++v)
    if (m.nodes.owner_dim[v] == OwnerDim::kSurface) parents.push_back(owner_parent(m.nodes, v, 0.25));
  ASSERT_EQ(parents.size(), 4u);
  EXPECT_EQ(derive_owner(parents, cad, 0).dim, OwnerDim::kVolume);
  const Vec3 x(kR * std::cos(0.1), kR * std::sin(0.1), 1.0);  // nearer face 0
  const Owner o = new_boundary_owner(parents, 0.99 * x, cad, 0);
  EXPECT_EQ(o.dim, OwnerDim::kSurface);
  EXPECT_EQ(o.id, 0);
  EXPECT_NEAR(o.u, 0.1, 1e-12);
  EXPECT_NEAR(o.v, 0.99, 1e-12);
  const Owner o1 = new_boundary_owner(parents, Vec3(x.x(), -x.y(), 1.0), cad, 0);
  EXPECT_EQ(o1.id, 1);
  // A parent owned by the volume: not a boundary point the rule can place; the volume stays.
  parents.push_back(owner_parent(m.nodes, 0, 0.1));
  EXPECT_EQ(new_boundary_owner(parents, x, cad, 0).dim, OwnerDim::kVolume);
  // Parents with a common face keep the owner rule's owner.
  const std::vector<OwnerParent> same{parents[0], parents[0]};
  const Owner os = new_boundary_owner(same, x, cad, 0);
  EXPECT_EQ(os.id, parents[0].owner.id);
  EXPECT_EQ(os.u, parents[0].owner.u);
}

// pump_housing's bolt-hole refinement left a new boundary node 1.4e-3 of the diagonal off the CAD:
// its parents straddled the seam of the hole. Refining such a hex by 3 puts the 12 new nodes of
// its outer side (4 on the edges across the seam, 4 inside) on the cylinder, owned by its faces.
TEST(NewBoundaryOwner, RefinedHexAcrossASeamStaysOnTheCylinder) {
  const HalfCylinders cad;
  const Mesh m = hex_across_the_seam();
  Mesh out;
  TemplateRefineReport r;
  ASSERT_TRUE(refine_region_templates(m, {0}, &cad, {}, out, &r).ok());
  EXPECT_EQ(out.num_hexes(), 27);
  EXPECT_EQ(r.projection_failures, 0);
  EXPECT_EQ(r.projected, 12);  // 4 along z (one face each), 4 across the seam, 4 inside
  EXPECT_EQ(expect_outer_side_on_the_cylinder(out), 16u);
  EXPECT_EQ(count_invalid(out), 0);
  EXPECT_TRUE(check_cad(out, cad).ok());
}

// Dicing the same hex by 3 with the CAD: the same 16 outer nodes on the cylinder.
TEST(NewBoundaryOwner, DicedHexAcrossASeamStaysOnTheCylinder) {
  const HalfCylinders cad;
  const Mesh m = hex_across_the_seam();
  DiceOptions o;
  o.copies = 3;
  Mesh out;
  DiceReport r;
  ASSERT_TRUE(dice(m, o, &cad, out, {}, &r).ok());
  EXPECT_EQ(out.num_hexes(), 27);
  EXPECT_EQ(r.projection_failures, 0);
  EXPECT_EQ(expect_outer_side_on_the_cylinder(out), 16u);
  EXPECT_EQ(count_invalid(out), 0);
  EXPECT_TRUE(check_cad(out, cad).ok());
}

}  // namespace
}  // namespace geode
