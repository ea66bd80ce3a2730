// Wedges (PaveOptions::wedge_ratio, pave.h): a coarse outer front paving toward a fine hole must
// refine as it goes. A disk of radius 4 with 16 intervals (edges of 1.57) around a hole of radius
// 0.5 with 32 (edges of 0.1); the size grows from 0.1 at the hole by 0.2 per unit of distance (0.8
// at the outer circle, so its edges are 2 sizes long). Without wedges the outer front cannot lay a
// row (its length is twice the target) and the hole's rows grow out to meet its coarse edges
// (as1_assembly.stp face 110's pattern); with them the first outer row has three edges per edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesher/surface/mesh_face.h"
#include "mesher/surface/pave.h"
#include "tests/surface/face_cases.h"

namespace geode::test {
namespace {

FaceBoundary coarse_disk_fine_hole(AnalyticCad& cad, Mesh& mesh) {
  cad.faces.push_back({Surf::kPlane, 1.0, 0});
  LoopBuilder lb(cad, mesh, 0);
  circle_loop(lb, 16, 4.0, 1.0, true);
  circle_loop(lb, 32, 0.5, 1.0, false);
  return lb.b;
}

double graded_size(const Vec3& p) { return 0.1 + 0.2 * std::max(0.0, std::hypot(p.x(), p.y()) - 0.5); }

struct Paved {
  Status pave = Status::Ok(), mesh = Status::Ok();
  Index paved_quads = 0;
  double paved_min_sj = 2;
  FaceFigures f;
};

// Paving alone (pave_face), and the whole face mesher (mesh_face: paving, cleanup, smoothing).
Paved pave(double wedge_ratio) {
  AnalyticCad cad;
  Mesh mesh;
  const FaceBoundary b = coarse_disk_fine_hole(cad, mesh);
  Paved r;
  surface::PaveOptions opt;
  opt.wedge_ratio = wedge_ratio;
  surface::LocalMesh lm;
  r.pave = surface::pave_face(cad, b, mesh, graded_size, opt, lm, {});
  for (const surface::LocalQuad& q : lm.quads) {
    if (q[0] == kNone) continue;
    ++r.paved_quads;
    r.paved_min_sj = std::min(r.paved_min_sj, surface::local_quad_sj(lm, q));
  }
  FaceMeshOptions fo;
  fo.scheme = FaceScheme::kPave;
  fo.pave = opt;
  const Index first = mesh.nodes.size();
  r.mesh = mesh_face(cad, b, graded_size, fo, mesh, {});
  r.f = face_figures(cad, mesh, b.face, first);
  std::printf("[figures] wedge_ratio %.1f: pave %s, %d quads, min SJ %.3f; mesh_face %s, %d quads, "
              "min SJ %.3f, %d inverted\n", wedge_ratio, r.pave.ok() ? "ok" : r.pave.message.c_str(),
              int(r.paved_quads), r.paved_min_sj, r.mesh.ok() ? "ok" : r.mesh.message.c_str(),
              int(r.f.quads), r.f.min_sj, int(r.f.inverted));
  return r;
}

TEST(PaveGrade, CoarseFrontGradesToAFineHole) {
  const Paved with = pave(1.6), without = pave(0.0);  // wedges are off by default
  ASSERT_TRUE(with.pave.ok()) << with.pave.message;
  ASSERT_TRUE(with.mesh.ok()) << with.mesh.message;
  EXPECT_EQ(with.f.inverted, 0);
  EXPECT_TRUE(with.f.closed);
  // Measured: 298 quads, min 0.585 with wedges; 365 quads, min 0.453 without.
  EXPECT_GE(with.f.min_sj, 0.5);
  EXPECT_GT(with.f.min_sj, without.f.min_sj + 0.05);
  EXPECT_LT(with.f.quads, without.f.quads);
}

}  // namespace
}  // namespace geode::test
