// Round trips through every format, determinism, and atomic writes.
#include "io/mesh_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/atomic_file.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

TEST(MeshFormat, ByExtension) {
  EXPECT_EQ(mesh_format_of("a/b.exo"), MeshFormat::kExodus);
  EXPECT_EQ(mesh_format_of("b.E"), MeshFormat::kExodus);
  EXPECT_EQ(mesh_format_of("b.vtu"), MeshFormat::kVtu);
  EXPECT_EQ(mesh_format_of("b.MSH"), MeshFormat::kMsh);
  EXPECT_EQ(mesh_format_of("b.inp"), MeshFormat::kInp);
  EXPECT_EQ(mesh_format_of("b.stl"), MeshFormat::kUnknown);
  EXPECT_EQ(mesh_format_of("vtu"), MeshFormat::kUnknown);
  EXPECT_STREQ(to_string(MeshFormat::kMsh), "msh");
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, HexGrid) {
  TempDir t;
  const std::string ext = GetParam(), path = t.file(std::string("grid.") + ext);
  const Mesh m = test::grid_mesh();
  ASSERT_TRUE(write_mesh(path, m).ok());
  EXPECT_EQ(t.entries(), 1u);  // no temporary file left beside it
  Mesh r;
  Status s = read_mesh(path, r);
  ASSERT_TRUE(s.ok()) << s.message;
  const bool owners = ext == "exo" || ext == "vtu";  // MSH and INP do not carry owners
  const bool node_sets = ext != "msh";               // MSH does not carry node sets
  test::expect_same_nodes(m, r, owners);
  test::expect_same_volume(m, r, node_sets);
  EXPECT_TRUE(r.quads.empty());
  if (ext == "exo" || ext == "vtu") {
    ASSERT_EQ(r.blocks.size(), 2u);
    EXPECT_EQ(r.blocks[0].volume, 4);
    EXPECT_EQ(r.blocks[1].volume, kNone);
  }
  if (ext == "vtu") {
    EXPECT_EQ(r.blocks[1].scheme, "sweep");
  }
  // The same mesh written again gives the same bytes.
  const std::string again = t.file(std::string("again.") + ext);
  ASSERT_TRUE(write_mesh(again, m).ok());
  EXPECT_EQ(test::slurp(path), test::slurp(again));
}

TEST_P(RoundTrip, QuadsOnly) {
  const std::string ext = GetParam();
  TempDir t;
  const std::string path = t.file("surface." + ext);
  const Mesh m = test::quad_mesh();
  ASSERT_TRUE(write_mesh(path, m).ok());
  Mesh r;
  Status s = read_mesh(path, r);
  ASSERT_TRUE(s.ok()) << s.message;
  test::expect_same_nodes(m, r, ext == "exo" || ext == "vtu");
  test::expect_same_quads(m, r);
  if (ext == "exo" || ext == "vtu") {
    EXPECT_EQ(r.quads, m.quads);  // order restored exactly
  }
}

TEST_P(RoundTrip, SecondTripIsIdentical) {
  // read(write(m)) written again gives the same bytes as write(m) for the lossless formats.
  const std::string ext = GetParam();
  TempDir t;
  Mesh r;
  ASSERT_TRUE(write_mesh(t.file("a." + ext), test::grid_mesh()).ok());
  ASSERT_TRUE(read_mesh(t.file("a." + ext), r).ok());
  ASSERT_TRUE(write_mesh(t.file("b." + ext), r).ok());
  if (ext == "vtu" || ext == "inp") {
    EXPECT_EQ(test::slurp(t.file("a." + ext)), test::slurp(t.file("b." + ext)));
  }
  Mesh r2;
  ASSERT_TRUE(read_mesh(t.file("b." + ext), r2).ok());
  test::expect_same_nodes(r, r2, true);
  test::expect_same_volume(r, r2, true);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values("exo", "vtu", "msh", "inp"));

TEST(RoundTrip, ExodusDotE) {
  TempDir t;
  Mesh r;
  ASSERT_TRUE(write_mesh(t.file("g.e"), test::grid_mesh()).ok());
  ASSERT_TRUE(read_mesh(t.file("g.e"), r).ok());
  EXPECT_EQ(r.num_hexes(), 8);
}

TEST(RoundTrip, MixedHexesAndQuadsExodusVtu) {
  Mesh m = test::grid_mesh();
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  m.quad_face = {2, kNone};
  for (const char* ext : {"exo", "vtu"}) {
    TempDir t;
    const std::string path = t.file(std::string("mixed.") + ext);
    ASSERT_TRUE(write_mesh(path, m).ok()) << ext;
    Mesh r;
    ASSERT_TRUE(read_mesh(path, r).ok()) << ext;
    test::expect_same_volume(m, r, true);
    EXPECT_EQ(r.quads, m.quads) << ext;
    EXPECT_EQ(r.quad_face, m.quad_face) << ext;
  }
}

TEST(RoundTrip, VtuCellQuality) {
  TempDir t;
  WriteOptions opt;
  opt.cell_quality = {1, 0.5, 0.25, 0.125, 1, 1, 1, -0.5};
  ASSERT_TRUE(write_mesh(t.file("q.vtu"), test::grid_mesh(), opt).ok());
  EXPECT_NE(test::slurp(t.file("q.vtu")).find("Name=\"scaled_jacobian\""), std::string::npos);
  opt.cell_quality.pop_back();  // wrong size: refused, nothing written
  Status s = write_mesh(t.file("bad.vtu"), test::grid_mesh(), opt);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(fs::exists(t.file("bad.vtu")));
}

TEST(Exodus, QaRecordHonoursSourceDateEpoch) {
  TempDir t;
  const Mesh m = test::grid_mesh();
  ::unsetenv("SOURCE_DATE_EPOCH");
  ASSERT_TRUE(write_mesh(t.file("a.exo"), m).ok());
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  ASSERT_TRUE(write_mesh(t.file("b.exo"), m).ok());
  ASSERT_TRUE(write_mesh(t.file("c.exo"), m).ok());
  ::unsetenv("SOURCE_DATE_EPOCH");
  const std::string a = test::slurp(t.file("a.exo")), b = test::slurp(t.file("b.exo"));
  EXPECT_NE(a.find("1970/01/01"), std::string::npos);
  EXPECT_NE(b.find("2023/11/14"), std::string::npos);  // 1700000000 = 2023-11-14 22:13:20 UTC
  EXPECT_NE(b.find("22:13:20"), std::string::npos);
  EXPECT_EQ(b, test::slurp(t.file("c.exo")));
}

TEST(Atomic, FailingWriteLeavesNothing) {
  TempDir t;
  const std::string path = t.file("out.vtu");
  std::string seen;
  Status s = write_atomically(path, [&](const std::string& tmp) {
    seen = tmp;
    test::spit(tmp, "half a file");
    return Status::Failed(path + ": simulated failure");
  });
  EXPECT_EQ(s.code, StatusCode::kFailed);
  EXPECT_FALSE(seen.empty());
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(t.entries(), 0u);
  s = write_atomically(path, [&](const std::string& tmp) -> Status {
    test::spit(tmp, "x");
    throw std::runtime_error("boom");
  });
  EXPECT_EQ(s.code, StatusCode::kInternal);
  EXPECT_EQ(t.entries(), 0u);
}

TEST(Atomic, FailedWriteKeepsTheOldFile) {
  TempDir t;
  const std::string path = t.file("keep.msh");
  ASSERT_TRUE(write_mesh(path, test::grid_mesh()).ok());
  const std::string before = test::slurp(path);
  Mesh broken = test::grid_mesh();
  broken.hexes[3][2] = 999;  // node index outside the mesh
  Status s = write_mesh(path, broken);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find(path), std::string::npos);
  EXPECT_EQ(test::slurp(path), before);
  EXPECT_EQ(t.entries(), 1u);
}

TEST(Atomic, MissingFolderFailsCleanly) {
  TempDir t;
  for (const char* ext : {"exo", "vtu", "msh", "inp"}) {
    const std::string path = t.file(std::string("no/such/dir/x.") + ext);
    Status s = write_mesh(path, test::grid_mesh());
    EXPECT_EQ(s.code, StatusCode::kBadInput) << ext;
    EXPECT_EQ(s.message.rfind(path, 0), 0u) << s.message;
  }
  EXPECT_EQ(t.entries(), 0u);
  Status s = write_mesh(t.file("x.stl"), test::grid_mesh());
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(t.entries(), 0u);
  s = write_mesh(t.file("empty.vtu"), Mesh());
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(t.entries(), 0u);
}

TEST(Atomic, ExodusWritesOnlyTheTemporaryThenRenames) {
  TempDir t;
  const std::string path = t.file("x.exo");
  std::string tmp_seen;
  // The Exodus writer must create its file at the temporary path it is given.
  Status s = write_atomically(path, [&](const std::string& tmp) {
    tmp_seen = tmp;
    Status w = write_mesh(tmp, test::grid_mesh());
    EXPECT_FALSE(fs::exists(path));
    return w;
  });
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(tmp_seen));
  EXPECT_EQ(t.entries(), 1u);
}

}  // namespace
}  // namespace geode
