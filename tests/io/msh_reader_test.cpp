// MSH files written by Gmsh itself (generated here with the gmsh CLI; skipped without it), MSH 2.2,
// and Gmsh re-saving our own files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <map>
#include <set>

#include "io/mesh_io.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

const char* kGmsh = "/usr/bin/gmsh";

const char* kBoxGeo = R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 2, 3};
Transfinite Curve{:} = 3;
Transfinite Surface{:};
Recombine Surface{:};
Transfinite Volume{:};
)";

bool run_gmsh(const std::string& args) {
  return std::system((std::string(kGmsh) + " " + args + " > /dev/null 2>&1").c_str()) == 0;
}

double corner_det(const Mesh& m, Index h) {
  const auto p = m.hex_points(h);
  return (p[1] - p[0]).cross(p[3] - p[0]).dot(p[4] - p[0]);
}

// The corners of side s of hex h.
std::array<Vec3, 4> side_points(const Mesh& m, Index h, int s) {
  std::array<Vec3, 4> p;
  for (int j = 0; j < 4; ++j) p[j] = m.nodes.point(m.hexes[h][kHexFaces[s][j]]);
  return p;
}

void expect_box(const Mesh& m) {
  ASSERT_EQ(m.nodes.size(), 27);
  ASSERT_EQ(m.num_hexes(), 8);
  for (Index h = 0; h < 8; ++h)
    EXPECT_NEAR(corner_det(m, h), 0.5 * 1.0 * 1.5, 1e-12) << "hex " << h;
  for (Index i = 0; i < 27; ++i) {
    EXPECT_TRUE(m.nodes.x[i] == 0 || m.nodes.x[i] == 0.5 || m.nodes.x[i] == 1);
    EXPECT_TRUE(m.nodes.z[i] == 0 || m.nodes.z[i] == 1.5 || m.nodes.z[i] == 3);
  }
}

class GmshBox : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kGmsh)) GTEST_SKIP() << "no " << kGmsh;
  }
  TempDir t;
};

TEST_F(GmshBox, Msh41WithPhysicalGroups) {
  test::spit(t.file("box.geo"), std::string(kBoxGeo) +
                                    "Physical Volume(\"solid\", 5) = {1};\n"
                                    "Physical Surface(\"bottom\", 11) = {5};\n");
  for (const char* fmt : {"msh41", "msh22"}) {
    const std::string out = t.file(std::string("box_") + fmt + ".msh");
    ASSERT_TRUE(run_gmsh("-3 " + t.file("box.geo") + " -o " + out + " -format " + fmt)) << fmt;
    Mesh m;
    Status s = read_mesh(out, m);
    ASSERT_TRUE(s.ok()) << s.message;
    expect_box(m);
    ASSERT_EQ(m.blocks.size(), 1u);
    EXPECT_EQ(m.blocks[0].id, 5);
    EXPECT_EQ(m.blocks[0].name, "solid");
    ASSERT_EQ(m.side_sets.size(), 1u) << fmt;
    const SideSet& ss = m.side_sets[0];
    EXPECT_EQ(ss.id, 11);
    EXPECT_EQ(ss.name, "bottom");
    ASSERT_EQ(ss.hex.size(), 4u);
    std::set<Index> hexes(ss.hex.begin(), ss.hex.end());
    EXPECT_EQ(hexes.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k)
      for (const Vec3& p : side_points(m, ss.hex[k], ss.side[k]))
        EXPECT_EQ(p.z(), 0.0);  // OCC face 5 is z = 0
    EXPECT_TRUE(m.quads.empty());
  }
}

TEST_F(GmshBox, Msh41WithoutPhysicalGroupsGivesSideSetPerSurface) {
  test::spit(t.file("box.geo"), kBoxGeo);
  const std::string out = t.file("box.msh");
  ASSERT_TRUE(run_gmsh("-3 " + t.file("box.geo") + " -o " + out + " -format msh41"));
  Mesh m;
  Status s = read_mesh(out, m);
  ASSERT_TRUE(s.ok()) << s.message;
  expect_box(m);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "volume1");
  ASSERT_EQ(m.side_sets.size(), 6u);
  std::set<std::pair<Index, int>> all;
  for (const SideSet& ss : m.side_sets) {
    EXPECT_EQ(ss.hex.size(), 4u) << ss.name;
    for (std::size_t k = 0; k < ss.hex.size(); ++k) all.insert({ss.hex[k], ss.side[k]});
  }
  EXPECT_EQ(all.size(), 24u);  // the 24 boundary faces, each once
  EXPECT_TRUE(m.quads.empty());
}

TEST_F(GmshBox, GmshReadsAndResavesOurFile) {
  const Mesh m = test::grid_mesh();
  ASSERT_TRUE(write_mesh(t.file("ours.msh"), m).ok());
  for (const char* fmt : {"msh41", "msh22"}) {
    const std::string out = t.file(std::string("resaved_") + fmt + ".msh");
    ASSERT_TRUE(run_gmsh(t.file("ours.msh") + " -0 -o " + out + " -format " + fmt)) << fmt;
    Mesh r;
    Status s = read_mesh(out, r);
    ASSERT_TRUE(s.ok()) << s.message;
    // Gmsh renumbers nodes and elements (and MSH 2.2 keeps 16 digits): compare through the
    // coordinates rounded to 1e-9.
    ASSERT_EQ(r.nodes.size(), m.nodes.size());
    auto key = [](const Mesh& mesh, Index i) {
      return std::array<long long, 3>{std::llround(mesh.nodes.x[i] * 1e9),
                                      std::llround(mesh.nodes.y[i] * 1e9),
                                      std::llround(mesh.nodes.z[i] * 1e9)};
    };
    std::map<std::array<long long, 3>, Index> by_xyz;
    for (Index i = 0; i < m.nodes.size(); ++i) by_xyz[key(m, i)] = i;
    ASSERT_EQ(by_xyz.size(), 27u);
    std::vector<Index> to_m(r.nodes.size());
    for (Index i = 0; i < r.nodes.size(); ++i) {
      auto it = by_xyz.find(key(r, i));
      ASSERT_NE(it, by_xyz.end()) << "node " << i << " moved";
      to_m[i] = it->second;
    }
    auto hex_set = [](const Mesh& mesh, const std::vector<Index>* map) {
      std::set<std::pair<Hex, std::string>> out;
      for (Index h = 0; h < mesh.num_hexes(); ++h) {
        Hex c = mesh.hexes[h];
        if (map)
          for (Index& v : c) v = (*map)[v];
        out.insert({c, mesh.blocks[mesh.hex_block[h]].name});
      }
      return out;
    };
    EXPECT_EQ(hex_set(m, nullptr), hex_set(r, &to_m));
    auto face_set = [](const Mesh& mesh, const std::vector<Index>* map) {
      std::set<std::pair<std::string, std::array<Index, 4>>> out;
      for (const SideSet& ss : mesh.side_sets)
        for (std::size_t k = 0; k < ss.hex.size(); ++k) {
          std::array<Index, 4> f;
          for (int j = 0; j < 4; ++j) {
            f[j] = mesh.hexes[ss.hex[k]][kHexFaces[ss.side[k]][j]];
            if (map) f[j] = (*map)[f[j]];
          }
          std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
          out.insert({ss.name, f});
        }
      return out;
    };
    EXPECT_EQ(face_set(m, nullptr), face_set(r, &to_m));
  }
}

TEST(Msh22, HandWritten) {
  TempDir t;
  const std::string p = t.file("v2.msh");
  test::spit(p,
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 9 \"steel "
             "part\"\n$EndPhysicalNames\n"
             "$Nodes\n8\n10 0 0 0\n11 1 0 0\n12 1 1 0\n13 0 1 0\n14 0 0 1\n15 1 0 1\n16 1 1 1\n17 "
             "0 1 1\n$EndNodes\n"
             "$Elements\n3\n1 15 2 0 1 10\n2 5 2 9 1 10 11 12 13 14 15 16 17\n3 3 2 4 2 14 15 16 "
             "17\n$EndElements\n");
  Mesh m;
  Status s = read_mesh(p, m);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(m.num_hexes(), 1);
  EXPECT_EQ(m.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.blocks[0].id, 9);
  EXPECT_EQ(m.blocks[0].name, "steel part");
  ASSERT_EQ(m.side_sets.size(), 1u);
  EXPECT_EQ(m.side_sets[0].id, 4);
  EXPECT_EQ(m.side_sets[0].side, std::vector<std::int8_t>{5});  // z = 1 is side 5
}

}  // namespace
}  // namespace geode
