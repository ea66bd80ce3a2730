// Small inline meshes and comparison helpers for the io tests.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mesher/core/hex_table.h"
#include "mesher/core/mesh.h"

namespace geode::test {

namespace fs = std::filesystem;

// A 2x2x2 hex grid of [0, 2/3] x [0, sqrt 2] x [0, pi] (coordinates that %.6g would not round
// trip), hexes in (k, j, i) order so the two blocks interleave: block 0 (id 1, "left part") for
// i = 0, block 1 (id 7, "right") for i = 1. Side sets: id 1 "face3" (x = 0, side 3, cad face 3),
// id 2 "face12" (z = max, side 5, cad face 12). Node set id 5 "fixed" (nodes at x = 0).
inline Mesh grid_mesh() {
  Mesh m;
  auto node = [](int i, int j, int k) { return static_cast<Index>(i + 3 * j + 9 * k); };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        Owner o;
        o.dim = static_cast<OwnerDim>((i + j + k) % 4);
        o.id = i * 10 + j - k;
        o.u = i / 3.0 + 1e-17 * j;
        o.v = std::exp(-double(k));
        m.nodes.add(Vec3(i / 3.0, j * std::sqrt(2.0) / 2, k * M_PI / 2 + 1e-13 * i), o);
      }
  m.blocks = {{1, "left part", 4, "map"}, {7, "right", kNone, "sweep"}};
  SideSet left{1, "face3", 3, {}, {}}, top{2, "face12", 12, {}, {}};
  NodeSet fixed{5, "fixed", {}};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const Index h = m.num_hexes();
        m.hexes.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                           node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                           node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
        m.hex_block.push_back(i);
        if (i == 0) {
          left.hex.push_back(h);
          left.side.push_back(3);
        }
        if (k == 1) {
          top.hex.push_back(h);
          top.side.push_back(5);
        }
      }
  for (Index v = 0; v < m.nodes.size(); v += 3) fixed.nodes.push_back(v);
  m.side_sets = {left, top};
  m.node_sets = {fixed};
  return m;
}

// Quads only (a `geode surface` output): two 2x2 patches, CAD faces 4 and 9, one quad of unknown
// face.
inline Mesh quad_mesh() {
  Mesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) {
      Owner o{OwnerDim::kSurface, i < 3 ? 4 : 9, i * 0.25, j / 7.0};
      if (i == 2) o = {OwnerDim::kCurve, 17, j / 3.0, 0.0};
      m.nodes.add(Vec3(i * 0.1, j / 9.0, std::sin(i + j)), o);
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) {
      const Index a = i + 5 * j;
      m.quads.push_back({a, a + 1, a + 6, a + 5});
      m.quad_face.push_back(i < 2 ? 4 : 9);
    }
  m.quad_face[7] = kNone;
  return m;
}

inline void expect_same_nodes(const Mesh& a, const Mesh& b, bool owners) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (Index i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes.x[i], b.nodes.x[i]) << "node " << i;
    EXPECT_EQ(a.nodes.y[i], b.nodes.y[i]) << "node " << i;
    EXPECT_EQ(a.nodes.z[i], b.nodes.z[i]) << "node " << i;
    if (!owners) continue;
    EXPECT_EQ(a.nodes.owner_dim[i], b.nodes.owner_dim[i]) << "node " << i;
    EXPECT_EQ(a.nodes.owner_id[i], b.nodes.owner_id[i]) << "node " << i;
    EXPECT_EQ(a.nodes.u[i], b.nodes.u[i]) << "node " << i;
    EXPECT_EQ(a.nodes.v[i], b.nodes.v[i]) << "node " << i;
  }
}

// Same hexes (in order), same block id and name per hex, same side sets and node sets.
inline void expect_same_volume(const Mesh& a, const Mesh& b, bool node_sets) {
  ASSERT_EQ(a.hexes, b.hexes);
  ASSERT_EQ(b.hex_block.size(), b.hexes.size());
  for (std::size_t h = 0; h < a.hexes.size(); ++h) {
    EXPECT_EQ(a.blocks[a.hex_block[h]].id, b.blocks[b.hex_block[h]].id) << "hex " << h;
    EXPECT_EQ(a.blocks[a.hex_block[h]].name, b.blocks[b.hex_block[h]].name) << "hex " << h;
  }
  ASSERT_EQ(a.side_sets.size(), b.side_sets.size());
  for (std::size_t k = 0; k < a.side_sets.size(); ++k) {
    EXPECT_EQ(a.side_sets[k].id, b.side_sets[k].id);
    EXPECT_EQ(a.side_sets[k].name, b.side_sets[k].name);
    EXPECT_EQ(a.side_sets[k].cad_face, b.side_sets[k].cad_face);
    EXPECT_EQ(a.side_sets[k].hex, b.side_sets[k].hex);
    EXPECT_EQ(a.side_sets[k].side, b.side_sets[k].side);
  }
  if (!node_sets) return;
  ASSERT_EQ(a.node_sets.size(), b.node_sets.size());
  for (std::size_t k = 0; k < a.node_sets.size(); ++k) {
    EXPECT_EQ(a.node_sets[k].id, b.node_sets[k].id);
    EXPECT_EQ(a.node_sets[k].name, b.node_sets[k].name);
    EXPECT_EQ(a.node_sets[k].nodes, b.node_sets[k].nodes);
  }
}

inline void expect_same_quads(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.quads.size(), b.quads.size());
  // Writers may group quads by face; compare as (face, corners) multisets.
  std::vector<std::pair<Index, Quad>> qa, qb;
  for (std::size_t q = 0; q < a.quads.size(); ++q) qa.push_back({a.quad_face[q], a.quads[q]});
  for (std::size_t q = 0; q < b.quads.size(); ++q) qb.push_back({b.quad_face[q], b.quads[q]});
  std::sort(qa.begin(), qa.end());
  std::sort(qb.begin(), qb.end());
  EXPECT_EQ(qa, qb);
  EXPECT_TRUE(b.hexes.empty());
}

// A fresh empty folder under the system temp dir, removed by the destructor.
struct TempDir {
  fs::path dir;
  TempDir() {
    std::random_device rd;
    dir = fs::temp_directory_path() /
          ("geode_io_test_" + std::to_string(rd()) + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string file(const std::string& name) const { return (dir / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace geode::test
