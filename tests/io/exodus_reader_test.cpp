// Exodus files not written by us: meshio's (netCDF-4/HDF5, combined "coord" variable, no names),
// generated here with /usr/bin/python3, meshio and netCDF4; skipped without them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "io/mesh_io.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

TEST(ExodusReader, MeshioWrittenNetcdf4) {
  if (!fs::exists("/usr/bin/python3") ||
      std::system("/usr/bin/python3 -c 'import meshio, netCDF4' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no python3 meshio + netCDF4";
  TempDir t;
  const Mesh m = test::grid_mesh();
  ASSERT_TRUE(write_mesh(t.file("g.inp"), m).ok());
  const std::string cmd = "/usr/bin/python3 -c \"import meshio; m = meshio.read('" +
                          t.file("g.inp") +
                          "'); m.point_sets = {}; m.cell_sets = {}; meshio.write('" +
                          t.file("mio.exo") + "', m)\" > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(test::slurp(t.file("mio.exo")).substr(1, 3), "HDF");
  Mesh r;
  Status s = read_mesh(t.file("mio.exo"), r);
  ASSERT_TRUE(s.ok()) << s.message;
  test::expect_same_nodes(m, r, false);
  ASSERT_EQ(r.num_hexes(), 8);
  ASSERT_EQ(r.blocks.size(), 2u);
  std::set<std::pair<Hex, int>> a, b;
  for (Index h = 0; h < 8; ++h) {
    a.insert({m.hexes[h], static_cast<int>(m.hex_block[h])});
    b.insert({r.hexes[h], static_cast<int>(r.hex_block[h])});
  }
  EXPECT_EQ(a, b);
  for (Index i = 0; i < r.nodes.size(); ++i) EXPECT_EQ(r.nodes.owner_dim[i], OwnerDim::kNone);
}

}  // namespace
}  // namespace geode
