// VTU files not written by us: meshio's ascii and base64 output (generated here with
// /usr/bin/python3 and meshio; skipped without them), a hand-made raw-appended file with UInt32
// headers, and a big-endian file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "io/mesh_io.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

bool have_meshio() {
  return fs::exists("/usr/bin/python3") &&
         std::system("/usr/bin/python3 -c 'import meshio' > /dev/null 2>&1") == 0;
}

// Writes the grid mesh with meshio from the .inp we write (coordinates as 17-digit decimals).
bool meshio_convert(const std::string& in, const std::string& out, const std::string& kwargs) {
  const std::string cmd = "/usr/bin/python3 -c \"import meshio, numpy; m = meshio.read('" + in +
                          "'); m.cell_data = {'block': [numpy.full(len(c.data), 7 if i else 1, "
                          "dtype=numpy.int32) for i, c in enumerate(m.cells)]};"
                          " m.cell_sets = {}; m.point_sets = {}; meshio.write('" +
                          out + "', m" + kwargs + ")\" > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

TEST(VtuReader, MeshioAsciiAndBase64) {
  if (!have_meshio()) GTEST_SKIP() << "no python3 meshio";
  TempDir t;
  const Mesh m = test::grid_mesh();
  ASSERT_TRUE(write_mesh(t.file("grid.inp"), m).ok());
  struct Case {
    const char* name;
    const char* kwargs;
    bool ok;
  };
  for (const Case& c : {Case{"ascii.vtu", ", binary=False", true},
                        Case{"base64.vtu", ", binary=True, compression=None", true},
                        Case{"zlib.vtu", ", binary=True, compression='zlib'", false}}) {
    ASSERT_TRUE(meshio_convert(t.file("grid.inp"), t.file(c.name), c.kwargs)) << c.name;
    Mesh r;
    Status s = read_mesh(t.file(c.name), r);
    if (!c.ok) {
      EXPECT_EQ(s.code, StatusCode::kBadInput);
      EXPECT_NE(s.message.find("compressed"), std::string::npos) << s.message;
      continue;
    }
    ASSERT_TRUE(s.ok()) << c.name << ": " << s.message;
    // meshio writes ascii with 12 significant digits, binary exactly.
    const double tol = std::string(c.name) == "ascii.vtu" ? 1e-10 : 0.0;
    ASSERT_EQ(r.nodes.size(), m.nodes.size());
    for (Index i = 0; i < m.nodes.size(); ++i)
      EXPECT_LE((r.nodes.point(i) - m.nodes.point(i)).norm(), tol * 4) << c.name << " node " << i;
    ASSERT_EQ(r.num_hexes(), 8) << c.name;
    // meshio groups cells per block (our .inp lists block 1 first); compare as sets.
    std::set<std::pair<Hex, Index>> a, b;
    for (Index h = 0; h < 8; ++h) {
      a.insert({m.hexes[h], m.blocks[m.hex_block[h]].id});
      b.insert({r.hexes[h], r.blocks[r.hex_block[h]].id});
    }
    EXPECT_EQ(a, b) << c.name;
  }
}

template <class T>
void put(std::string& s, T v, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

// One unit hex and one quad on its top, raw appended with UInt32 headers, either byte order.
std::string raw_vtu(bool big) {
  std::string data;
  std::vector<std::string> decl;
  std::uint32_t off = 0;
  auto add = [&](const std::string& tag, const std::string& payload) {
    decl.push_back(tag + " format=\"appended\" offset=\"" + std::to_string(off) + "\"/>");
    put<std::uint32_t>(data, static_cast<std::uint32_t>(payload.size()), big);
    data += payload;
    off += 4 + static_cast<std::uint32_t>(payload.size());
  };
  std::string pts, conn, offs, types;
  for (int k = 0; k < 8; ++k) {
    put<float>(pts, static_cast<float>(kHexCornerRef[k][0]), big);
    put<float>(pts, static_cast<float>(kHexCornerRef[k][1]), big);
    put<float>(pts, static_cast<float>(kHexCornerRef[k][2]) * 0.5f, big);
  }
  for (int v : {0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7}) put<std::int32_t>(conn, v, big);
  put<std::int32_t>(offs, 8, big);
  put<std::int32_t>(offs, 12, big);
  types += '\x0c';
  types += '\x09';
  add("<DataArray type=\"Float32\" NumberOfComponents=\"3\"", pts);
  add("<DataArray type=\"Int32\" Name=\"connectivity\"", conn);
  add("<DataArray type=\"Int32\" Name=\"offsets\"", offs);
  add("<DataArray type=\"UInt8\" Name=\"types\"", types);
  return std::string(
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"") +
         (big ? "BigEndian" : "LittleEndian") +
         "\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"8\" NumberOfCells=\"2\">\n<Points>" +
         decl[0] + "</Points>\n<Cells>" + decl[1] + decl[2] + decl[3] +
         "</Cells>\n</Piece>\n</UnstructuredGrid>\n"
         "<AppendedData encoding=\"raw\">\n_" +
         data + "\n</AppendedData>\n</VTKFile>\n";
}

TEST(VtuReader, RawAppendedBothByteOrders) {
  TempDir t;
  for (bool big : {false, true}) {
    const std::string p = t.file(big ? "big.vtu" : "little.vtu");
    test::spit(p, raw_vtu(big));
    Mesh r;
    Status s = read_mesh(p, r);
    ASSERT_TRUE(s.ok()) << s.message;
    ASSERT_EQ(r.nodes.size(), 8);
    EXPECT_EQ(r.nodes.z[7], 0.5);
    EXPECT_EQ(r.nodes.x[1], 1.0);
    ASSERT_EQ(r.num_hexes(), 1);
    EXPECT_EQ(r.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
    ASSERT_EQ(r.num_quads(), 1);
    EXPECT_EQ(r.quads[0], (Quad{4, 5, 6, 7}));
    EXPECT_EQ(r.quad_face[0], kNone);
    EXPECT_EQ(r.blocks.size(), 1u);
    // A header claiming more bytes than the file holds.
    std::string bad = raw_vtu(big);
    const std::size_t us = bad.find("\n_") + 2;
    bad[big ? us : us + 3] = '\x7f';
    test::spit(p, bad);
    s = read_mesh(p, r);
    EXPECT_EQ(s.code, StatusCode::kBadInput);
    EXPECT_NE(s.message.find("truncated"), std::string::npos) << s.message;
  }
}

TEST(VtuReader, AsciiWithNonPositiveBlockIdsCanBeWrittenBack) {
  TempDir t;
  const std::string p = t.file("zero.vtu");
  test::spit(
      p,
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"12\" "
      "NumberOfCells=\"2\">"
      "<CellData><DataArray type=\"Int32\" Name=\"block\">0 -3</DataArray></CellData>"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0 2 1 0 2 0 1 2 1 1</DataArray></Points>"
      "<Cells><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3 4 5 6 7 1 8 9 2 5 10 11 "
      "6</DataArray>"
      "<DataArray type=\"Int32\" Name=\"offsets\">8 16</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\">12 "
      "12</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>");
  Mesh r;
  Status s = read_mesh(p, r);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(r.blocks.size(), 2u);
  EXPECT_GT(r.blocks[0].id, 0);
  EXPECT_GT(r.blocks[1].id, 0);
  EXPECT_NE(r.blocks[0].id, r.blocks[1].id);
  EXPECT_NE(r.hex_block[0], r.hex_block[1]);
  for (const char* ext : {"exo", "vtu", "msh", "inp"}) {
    s = write_mesh(t.file(std::string("back.") + ext), r);
    EXPECT_TRUE(s.ok()) << ext << ": " << s.message;
  }
}

}  // namespace
}  // namespace geode
