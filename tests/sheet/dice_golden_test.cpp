// The dicer's output against that of the previous implementation (mesher/sheet/dice.cpp before the
// single-pass rewrite, commit 2db8c6a): the node numbering, positions, owners, hexes, blocks,
// quads and side sets are kept, so the outputs must be byte-identical. The constants below are the
// FNV-1a hashes of the old implementation's output arrays, recorded by running this test against
// it; a change of numbering or of floating-point evaluation order breaks them.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "mesher/sheet/associate.h"
#include "mesher/sheet/dice.h"
#include "tests/sheet/sheet_meshes.h"

namespace geode {
namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    bytes(&n, sizeof n);
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
};

// The hash of everything dicing writes.
std::uint64_t mesh_hash(const Mesh& m) {
  Fnv f;
  f.add(m.nodes.x);
  f.add(m.nodes.y);
  f.add(m.nodes.z);
  f.add(m.nodes.owner_dim);
  f.add(m.nodes.owner_id);
  f.add(m.nodes.u);
  f.add(m.nodes.v);
  f.add(m.hexes);
  f.add(m.hex_block);
  f.add(m.quads);
  f.add(m.quad_face);
  for (const SideSet& s : m.side_sets) {
    f.add(s.hex);
    f.add(s.side);
  }
  return f.h;
}

// Dices at one and two threads, checks both give `expected` (printed on a mismatch).
void expect_hash(const Mesh& m, const DiceOptions& o, const CadQuery* cad, std::uint64_t expected,
                 const char* what) {
  for (int threads : {1, 2}) {
    Mesh out;
    Context ctx;
    ctx.threads = threads;
    ASSERT_TRUE(dice(m, o, cad, out, ctx).ok()) << what;
    const std::uint64_t h = mesh_hash(out);
    char buf[32];
    std::snprintf(buf, sizeof buf, "0x%016llxull", static_cast<unsigned long long>(h));
    EXPECT_EQ(h, expected) << what << " at " << threads << " threads: hash " << buf << ", "
                           << out.num_hexes() << " hexes, " << out.nodes.size() << " nodes";
  }
}

Mesh with_side_set_and_quad(Mesh m) {
  SideSet ss;
  ss.id = 1;
  ss.hex = {0, 1};
  ss.side = {4, 4};
  m.side_sets.push_back(ss);
  m.quads.push_back({m.hexes[0][0], m.hexes[0][3], m.hexes[0][2], m.hexes[0][1]});
  m.quad_face.push_back(7);
  return m;
}

TEST(DiceGolden, GridsAllAndSomeSheets) {
  const Mesh g = with_side_set_and_quad(test::grid_mesh(4, 3, 3, 0.2));
  DiceOptions o;
  o.copies = 3;
  expect_hash(g, o, nullptr, 0x90cd2409ca3877aeull, "grid 4x3x3 by 3");
  o.copies = 2;
  expect_hash(g, o, nullptr, 0x3b55f8c8b33b5fe7ull, "grid 4x3x3 by 2");
  o.copies = 4;
  o.sheets = {1, 5};
  expect_hash(g, o, nullptr, 0xfaf83d9035b29990ull, "grid 4x3x3 sheets 1, 5 by 4");
}

TEST(DiceGolden, GradedAndSelfIntersecting) {
  const Mesh g = test::grid_mesh(3, 2, 2, 0.15);
  DiceOptions o;
  o.copies = 3;
  o.cuts = {0.1, 0.4};
  expect_hash(g, o, nullptr, 0xa13821b9ec443e57ull, "grid 3x2x2 graded");
  const Mesh r = test::twisted_ring(8);
  DiceOptions t;
  t.copies = 3;
  expect_hash(r, t, nullptr, 0x80e0ed4d3d4420c4ull, "twisted ring by 3");
}

TEST(DiceGolden, BoxOwnersProjected) {
  Mesh m = test::grid_mesh(2, 2, 3, 0.1);
  const test::AnalyticCad cad = test::make_box(2, 2, 3);
  test::own_by_box(m, cad, 2, 2, 3);
  DiceOptions o;
  o.copies = 3;
  expect_hash(m, o, &cad, 0x4ed6d4c763cb7e35ull, "box by 3 with the CAD");
  expect_hash(m, o, nullptr, 0x90769c8c7c999f15ull, "box by 3 without the CAD");
}

// A Geode mesh (faces in every orientation relative to their hexes), without its CAD.
TEST(DiceGolden, GeodeCylinderMesh) {
  Mesh m;
  ASSERT_TRUE(read_mesh(std::string(GEODE_TEST_DATA) + "/cylinder_geode.exo", m).ok());
  DiceOptions o;
  o.copies = 3;
  expect_hash(m, o, nullptr, 0x81170c78c19f9d09ull, "cylinder_geode.exo by 3");
}

// The same mesh with its CAD: owners derived and boundary nodes projected onto the cylinder.
TEST(DiceGolden, GeodeCylinderMeshOnTheCad) {
  const std::string brep = std::string(GEODE_MODELS_DIR) + "/cylinder.brep";
  if (!std::filesystem::exists(brep)) GTEST_SKIP() << "no cylinder.brep in " << GEODE_MODELS_DIR;
  Mesh m;
  ASSERT_TRUE(read_mesh(std::string(GEODE_TEST_DATA) + "/cylinder_geode.exo", m).ok());
  CadModel cad;
  ImprintOptions io;
  io.overlap = OverlapPolicy::kKeep;
  ImprintReport ir;
  ASSERT_TRUE(CadModel::load(brep, cad).ok() && cad.imprint_merge(io, ir).ok());
  AssociateOptions ao;
  ao.reference_length = cad.bbox().diagonal();
  ASSERT_TRUE(associate_cad(m, cad, ao).ok());
  DiceOptions o;
  o.copies = 2;
  // Hash changed in issue 7's second wave: association no longer rounds nodes already within
  // keep_tol of the CAD onto it, and gives each vertex to one node (associate.h).
  expect_hash(m, o, &cad, 0x096fd3ad5d205085ull, "cylinder_geode.exo by 2 on the CAD");
}

}  // namespace
}  // namespace geode
