// The 26-hex transition template (issue 4): counts, tiling, boundary patterns, the recorded
// embedding's quality, its reproduction by the optimizer, instantiation into distorted hosts, and
// a necklace ring filled with it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <map>
#include <random>
#include <set>

#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/volume/geode/necklace.h"
#include "mesher/volume/geode/template.h"
#include "mesher/volume/geode/template_embedding.h"
#include "mesher/volume/geode/template_instantiate.h"
#include "tests/volume/box_shell.h"

namespace geode {
namespace {

std::array<Vec3, 8> unit_cube() {
  std::array<Vec3, 8> h;
  for (int c = 0; c < 8; ++c)
    h[c] = Vec3(kHexCornerRef[c][0], kHexCornerRef[c][1], kHexCornerRef[c][2]);
  return h;
}

TEST(TransitionTemplate, HasEveryPublishedCountAndProperty) {
  for (int d : {0, 1}) {
    const CanonicalTemplate t = transition_template(d);
    ASSERT_EQ(t.points.size(), 48u);
    const TemplateReport r = check_transition_template(t.points, t.hexes, d);
    EXPECT_TRUE(r.ok()) << r.problem;
    EXPECT_EQ(r.hexes, 26);
    EXPECT_EQ(r.nodes, 48);
    EXPECT_EQ(r.boundary_nodes, 32);
    EXPECT_EQ(r.interior_nodes, 16);
    EXPECT_EQ(r.edges, 114);
    EXPECT_EQ(r.faces, 93);
    EXPECT_EQ(r.boundary_faces, 30);
    EXPECT_TRUE(r.bottom_is_2x2);
    EXPECT_TRUE(r.top_is_diced_triangles);
    EXPECT_TRUE(r.sides_mirror_symmetric);
    EXPECT_TRUE(r.all_valid_exact);
    EXPECT_NEAR(r.volume, 1.0, 1e-12);
    EXPECT_GE(r.min_scaled_jacobian, 0.4);
  }
}

TEST(TransitionTemplate, InteriorFacesAreSharedByExactlyTwoHexes) {
  const CanonicalTemplate t = transition_template(0);
  std::map<std::array<int, 4>, int> faces;
  for (const auto& h : t.hexes)
    for (const auto& f : kHexFaces) {
      std::array<int, 4> k = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  int boundary = 0;
  for (const auto& [k, n] : faces) {
    ASSERT_LE(n, 2);
    if (n == 2) continue;
    ++boundary;
    // A face seen once lies on one face of the cube.
    bool on_cube = false;
    for (int axis = 0; axis < 3; ++axis)
      for (double v : {0.0, 1.0}) {
        bool all = true;
        for (int i : k) all = all && std::abs(t.points[i][axis] - v) < 1e-12;
        on_cube = on_cube || all;
      }
    EXPECT_TRUE(on_cube);
  }
  EXPECT_EQ(boundary, 30);
}

// Every side face carries the same node positions in its own (along, up) frame: what lets two
// templates placed side by side in any orientation match.
TEST(TransitionTemplate, SidePatternIsTheSameOnAllFourSides) {
  const CanonicalTemplate t = transition_template(0);
  std::array<std::set<std::pair<long, long>>, 4> local;
  for (const Vec3& p : t.points)
    for (int s = 0; s < 4; ++s) {
      const int axis = kHexFaceAxis[s];
      const double v = kHexCornerRef[kHexFaces[s][0]][axis];
      if (std::abs(p[axis] - v) > 1e-12) continue;
      const double along = p[1 - axis];
      const double a = std::min(along, 1 - along);  // the mirror makes both ends alike
      local[s].insert({std::lround(a * 1e9), std::lround(p.z() * 1e9)});
    }
  for (int s = 1; s < 4; ++s) EXPECT_EQ(local[s], local[0]) << "side " << s;
  EXPECT_EQ(local[0].size(), 6u);  // (0,0) (0.5,0) (0,1) (0.5,1) L/R and C
}

TEST(TransitionTemplate, DiagonalOneIsAQuarterTurnOfDiagonalZero) {
  const CanonicalTemplate a = transition_template(0), b = transition_template(1);
  ASSERT_EQ(a.hexes, b.hexes);
  for (std::size_t i = 0; i < a.points.size(); ++i)
    EXPECT_LT((b.points[i] - Vec3(1 - a.points[i].y(), a.points[i].x(), a.points[i].z())).norm(),
              1e-15);
  EXPECT_NEAR(min_scaled_jacobian(a.points, a.hexes), min_scaled_jacobian(b.points, b.hexes),
              1e-12);
}

// The recorded embedding is what the optimizer reaches from the barycentric start.
TEST(TransitionTemplate, OptimizerReproducesTheRecordedEmbedding) {
  const CanonicalTemplate t = transition_template(0);
  const TemplateBoundary b = transition_template_boundary(0, SidePattern::kBottomFan);
  const EmbeddingResult r = optimize_template_embedding(b.nodes, transition_template_hexes(), 16);
  EXPECT_LT(r.min_sj_start, 0.2);
  EXPECT_GE(r.min_sj, 0.4);
  EXPECT_GE(r.shortest_edge, EmbeddingOptions{}.min_edge - 1e-9);
  EXPECT_NEAR(r.min_sj, min_scaled_jacobian(t.points, t.hexes), 1e-6);
  for (const auto& h : t.hexes) {
    std::array<Vec3, 8> p;
    for (int k = 0; k < 8; ++k) p[k] = r.points[h[k]];
    EXPECT_TRUE(hex_valid_exact(p));
  }
}

// Issue 4's moderately distorted hex: the top face scaled by 0.8 about its centre and sheared by
// 0.2. Re-optimizing after the map must beat the map alone.
TEST(TransitionTemplate, LocalOptimizationMattersInADistortedHost) {
  std::array<Vec3, 8> h = unit_cube();
  for (int c = 4; c < 8; ++c)
    h[c] = Vec3(0.5, 0.5, 1) + 0.8 * (h[c] - Vec3(0.5, 0.5, 1)) + Vec3(0.2, 0, 0);
  const InstantiateResult r = instantiate_template(h, transition_template(0));
  RecordProperty("mapped_min_sj", std::to_string(r.mapped_min_sj));
  RecordProperty("optimized_min_sj", std::to_string(r.min_sj));
  EXPECT_GT(r.mapped_min_sj, 0.2);
  EXPECT_GT(r.min_sj, r.mapped_min_sj + 0.03);
  for (const auto& hx : transition_template(0).hexes) {
    std::array<Vec3, 8> p;
    for (int k = 0; k < 8; ++k) p[k] = r.points[hx[k]];
    EXPECT_TRUE(hex_valid_exact(p));
  }
}

// Ten thousand random convex hosts (corners moved by up to 20% of the edge length): after the
// local optimization at least 99.9% are valid everywhere by the exact test. As in the pipeline, an
// instance is optimized only when the trilinear map leaves it invalid or below 0.1.
TEST(TransitionTemplate, TenThousandRandomHosts) {
  const int n = 10000;
  const CanonicalTemplate t = transition_template(0);
  std::vector<std::array<Vec3, 8>> hosts(n);
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (auto& h : hosts) {
    h = unit_cube();
    for (Vec3& p : h) p += Vec3(u(rng), u(rng), u(rng));
  }
  auto all_valid = [&t](const std::vector<Vec3>& pts) {
    for (const auto& hx : t.hexes) {
      std::array<Vec3, 8> p;
      for (int k = 0; k < 8; ++k) p[k] = pts[hx[k]];
      if (!hex_valid_exact(p)) return false;
    }
    return true;
  };
  std::vector<char> valid(n, 0), optimized(n, 0);
  std::vector<double> mapped(n, 0.0), sj(n, 0.0);
  tbb::parallel_for(0, n, [&](int i) {
    InstantiateOptions opt;
    opt.optimize = false;
    InstantiateResult r = instantiate_template(hosts[i], t, opt);
    mapped[i] = r.mapped_min_sj;
    bool ok = all_valid(r.points);
    if (!ok || r.mapped_min_sj < 0.1) {
      opt.optimize = true;
      r = instantiate_template(hosts[i], t, opt);
      ok = all_valid(r.points);
      optimized[i] = 1;
    }
    valid[i] = ok;
    sj[i] = r.min_sj;
  });
  int good = 0, worst = 0, worst_mapped = 0, reoptimized = 0;
  for (int i = 0; i < n; ++i) {
    good += valid[i];
    reoptimized += optimized[i];
    if (sj[i] < sj[worst]) worst = i;
    if (mapped[i] < mapped[worst_mapped]) worst_mapped = i;
  }
  RecordProperty("valid", good);
  RecordProperty("worst_min_sj", std::to_string(sj[worst]));
  std::printf("transition template in %d random hosts: %d optimized, %d valid; worst min SJ %.4f "
              "(host %d, mapped %.4f); worst mapped %.4f\n",
              n, reoptimized, good, sj[worst], worst, mapped[worst], mapped[worst_mapped]);
  EXPECT_GE(good, n - n / 1000);
}

// A box's shell of necklace hexes (several per face, corners included), every one filled with the
// template: conformal, valid, and its inner boundary is the diced triangulation of the void.
TEST(TransitionTemplate, NecklaceRingIsConformalAndMeetsTheDicedVoid) {
  const int m = 2;
  std::vector<NecklaceHex> nk;
  Mesh host = box_shell(m, nk, 1.6);
  choose_void_diagonals(host, nk);
  NecklaceResult r;
  ASSERT_TRUE(fill_necklace(host, nk, transition_template(0), r).ok());
  const Index hosts = 6 * m * m;
  EXPECT_EQ(r.mesh.num_hexes(), 26 * hosts);
  std::map<std::array<Index, 4>, int> faces;
  double min_sj = 1.0;
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    EXPECT_TRUE(hex_valid_exact(r.mesh.hex_points(h))) << h;
    min_sj = std::min(min_sj, hex_scaled_jacobian(r.mesh.hex_points(h)));
    for (const auto& f : kHexFaces) {
      std::array<Index, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = r.mesh.hexes[h][f[i]];
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  }
  RecordProperty("min_sj", std::to_string(min_sj));
  EXPECT_GT(min_sj, 0.1);  // mapped only (fill_necklace does not optimize): 0.166 measured
  int outer = 0;
  std::set<std::array<Index, 4>> inner;
  for (const auto& [k, c] : faces) {
    ASSERT_LE(c, 2);  // no face in three hexes
    if (c != 1) continue;
    bool in = true;
    for (Index v : k) {
      const Vec3 p = r.mesh.nodes.point(v);
      in = in && (p.array() >= 1 - 1e-9).all() && (p.array() <= 2 + 1e-9).all();
    }
    if (in) inner.insert(k);
    else ++outer;
  }
  // Outside: the 2x2 dicing of every outer quad; nothing else is open (conformal sides).
  EXPECT_EQ(outer, 4 * hosts);
  // Inside: the void triangles diced into 3 quads each, node for node.
  ASSERT_EQ(r.void_triangles.size(), 2u * hosts);
  std::set<std::array<Index, 4>> vq;
  for (Quad q : r.void_quads) {
    std::sort(q.begin(), q.end());
    vq.insert(q);
  }
  EXPECT_EQ(vq.size(), 6u * hosts);
  EXPECT_EQ(vq, inner);
  // The void triangles close up: each directed edge once, its reverse once.
  std::map<std::pair<Index, Index>, int> directed;
  for (const auto& t : r.void_triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  for (const auto& [e, c] : directed) {
    EXPECT_EQ(c, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
}

// Two hosts sharing a side get the same nodes on it whatever their diagonals (moved here from the
// removed bottom_fan_template test, which embedded a second copy of this connectivity).
TEST(TransitionTemplate, NeighbouringHostsWithEitherDiagonalAreConformal) {
  // Two unit hosts side by side along x; each diagonal combination.
  for (int da : {4, 5})
    for (int db : {4, 5}) {
      Mesh host;
      for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 3; ++i) host.nodes.add({double(i), double(j), double(k)});
      auto id = [](int i, int j, int k) { return i + 3 * j + 6 * k; };
      for (int i = 0; i < 2; ++i)
        host.hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
                              id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
      std::vector<NecklaceHex> n = {{0, 5, da}, {1, 5, db}};
      NecklaceResult out;
      ASSERT_TRUE(fill_necklace(host, n, transition_template(0), out).ok());
      EXPECT_EQ(out.mesh.num_hexes(), 52);
      EXPECT_EQ(out.mesh.nodes.size(), 48 * 2 - 9) << da << " " << db;  // the shared side once
      const ConformityReport c = check_conformity(out.mesh);
      EXPECT_TRUE(c.ok()) << da << " " << db;
      for (Index h = 0; h < out.mesh.num_hexes(); ++h)
        EXPECT_TRUE(hex_valid_exact(out.mesh.hex_points(h)));
    }
}

}  // namespace
}  // namespace geode
