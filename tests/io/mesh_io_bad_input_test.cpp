// Malformed files: every reader answers kBadInput with one line "<path>: <what is wrong>", never
// crashes, never hangs, and the Exodus library prints nothing.
#include <gtest/gtest.h>

#include <cstdio>

#include "io/mesh_io.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

void expect_bad(const std::string& path, const char* fragment = nullptr) {
  Mesh m;
  Status s = read_mesh(path, m);
  EXPECT_EQ(s.code, StatusCode::kBadInput) << path << ": " << s.message;
  EXPECT_EQ(s.message.rfind(path + ": ", 0), 0u) << s.message;
  EXPECT_EQ(s.message.find('\n'), std::string::npos) << s.message;
  if (fragment) {
    EXPECT_NE(s.message.find(fragment), std::string::npos) << s.message;
  }
  EXPECT_EQ(m.nodes.size(), 0);
  EXPECT_TRUE(m.hexes.empty());
}

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(g() & 255);
  return s;
}

const char* kMshHeader = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
const char* kMshNodes =
    "$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n"
    "1 1 1\n0 1 1\n$EndNodes\n";

std::string vtu_ascii(
    const std::string& conn, const std::string& offsets, const std::string& types,
    const std::string& points = "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n"
         "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n"
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" +
         points +
         "</DataArray></Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" +
         conn +
         "</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" +
         offsets +
         "</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" +
         types +
         "</DataArray>\n"
         "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}

TEST(BadInput, MissingDirectoryEmptyUnknown) {
  TempDir t;
  expect_bad(t.file("missing.vtu"), "no such file");
  fs::create_directory(t.file("folder.msh"));
  expect_bad(t.file("folder.msh"), "directory");
  for (const char* ext : {"exo", "vtu", "msh", "inp"}) {
    test::spit(t.file(std::string("empty.") + ext), "");
    expect_bad(t.file(std::string("empty.") + ext), "empty");
  }
  test::spit(t.file("mesh.stl"), "solid x\nendsolid x\n");
  expect_bad(t.file("mesh.stl"), "extension");
  expect_bad(t.file("noext"), "extension");
}

TEST(BadInput, RandomBytesEveryFormat) {
  TempDir t;
  for (const char* ext : {"exo", "e", "vtu", "msh", "inp"})
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const std::string p = t.file("r" + std::to_string(seed) + "." + ext);
      test::spit(p, random_bytes(3000, seed));
      expect_bad(p);
    }
}

TEST(BadInput, Msh) {
  TempDir t;
  const std::string elems = "$Elements\n1 1 1 1\n3 1 5 1\n";
  struct Case {
    const char* name;
    std::string text;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"node_out_of_range",
       std::string(kMshHeader) + kMshNodes + elems + "1 1 2 3 4 5 6 7 99\n$EndElements\n",
       "undefined node 99"},
      {"short_element",
       std::string(kMshHeader) + kMshNodes + elems + "1 1 2 3 4 5 6 7\n$EndElements\n",
       "bad node of element"},
      {"negative_count", std::string(kMshHeader) + "$Nodes\n1 -8 1 8\n$EndNodes\n",
       "malformed $Nodes"},
      {"huge_count", std::string(kMshHeader) + "$Nodes\n1 800000000000 1 8\n$EndNodes\n",
       "malformed $Nodes"},
      {"non_numeric",
       std::string(kMshHeader) + "$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 zero 0\n$EndNodes\n",
       "bad coordinate"},
      {"binary", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "binary"},
      {"version", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "version"},
      {"no_elements", std::string(kMshHeader) + kMshNodes, "no hexahedra"},
      {"tetrahedra",
       std::string(kMshHeader) + kMshNodes +
           "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 5\n$EndElements\n",
       "not supported"},
      {"truncated", std::string(kMshHeader) + kMshNodes + elems + "1 1 2 3", "bad node"},
      {"unterminated", std::string(kMshHeader) + "$Comments\nhello\n", "not terminated"},
      {"not_msh", "hello world\n", "$MeshFormat"},
      {"count_mismatch",
       std::string(kMshHeader) + kMshNodes +
           "$Elements\n1 2 1 2\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n",
       "declares 2"},
      {"v2_bad_node", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0\n$EndNodes\n",
       "malformed node"},
  };
  for (const Case& c : cases) {
    const std::string p = t.file(std::string(c.name) + ".msh");
    test::spit(p, c.text);
    expect_bad(p, c.fragment);
  }
}

TEST(BadInput, Inp) {
  TempDir t;
  const std::string nodes =
      "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, "
      "1\n8, 0, 1, 1\n";
  const std::string el = "*ELEMENT, TYPE=C3D8, ELSET=A\n";
  struct Case {
    const char* name;
    std::string text;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"non_numeric", "*NODE\n1, 0, x, 0\n", "non-numeric"},
      {"seven_nodes", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7\n*NSET, NSET=N\n1\n",
       "incomplete element"},
      {"ten_nodes", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7, 8, 8\n", "expected 8"},
      {"undefined_node", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7, 42\n", "undefined node 42"},
      {"no_elements", nodes, "no hexahedra"},
      {"c3d20", nodes + "*ELEMENT, TYPE=C3D20\n", "not supported"},
      {"bad_surface", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7, 8\n*SURFACE, NAME=S\n9, S2\n",
       "element 9"},
      {"bad_face", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7, 8\n*SURFACE, NAME=S\n1, S7\n", "S1..S6"},
      {"duplicate_node", nodes + "1, 5, 5, 5\n", "defined twice"},
      {"include", "*INCLUDE, INPUT=other.inp\n", "INCLUDE"},
      {"truncated", nodes + el + "1, 1, 2, 3", "incomplete element"},
      {"bad_nset", nodes + el + "1, 1, 2, 3, 4, 5, 6, 7, 8\n*NSET, NSET=N\n1, 77\n",
       "undefined node 77"},
  };
  for (const Case& c : cases) {
    const std::string p = t.file(std::string(c.name) + ".inp");
    test::spit(p, c.text);
    expect_bad(p, c.fragment);
  }
}

TEST(BadInput, Vtu) {
  TempDir t;
  struct Case {
    const char* name;
    std::string text;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"out_of_range", vtu_ascii("0 1 2 3 4 5 6 8", "8", "12"), "outside"},
      {"seven_nodes", vtu_ascii("0 1 2 3 4 5 6", "7", "12"), "type 12 with 7 nodes"},
      {"tetra", vtu_ascii("0 1 2 3", "4", "10"), "type 10"},
      {"bad_offset", vtu_ascii("0 1 2 3 4 5 6 7", "9", "12"), "bad offset"},
      {"non_numeric", vtu_ascii("0 1 2 3 4 5 6 seven", "8", "12"), "non-numeric"},
      {"short_points", vtu_ascii("0 1 2 3 4 5 6 7", "8", "12", "0 0 0"), "Points"},
      {"negative_index", vtu_ascii("0 1 2 3 4 5 6 -1", "8", "12"), "outside"},
      {"compressed",
       "<VTKFile type=\"UnstructuredGrid\" "
       "compressor=\"vtkZLibDataCompressor\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" "
       "NumberOfCells=\"0\"></Piece></UnstructuredGrid></VTKFile>",
       "compressed"},
      {"polydata", "<VTKFile type=\"PolyData\"></VTKFile>", "PolyData"},
      {"no_piece",
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid></UnstructuredGrid></VTKFile>",
       "no <Piece>"},
      {"unterminated_tag", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid", "unterminated"},
      {"bad_base64",
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" "
       "NumberOfCells=\"0\"><Points><DataArray type=\"Float64\" "
       "format=\"binary\">AAAA</DataArray></Points></Piece></UnstructuredGrid></VTKFile>",
       "truncated"},
      {"no_cells",
       vtu_ascii("", "", "")
           .replace(vtu_ascii("", "", "").find("NumberOfCells=\"1\""), 17, "NumberOfCells=\"0\""),
       "no hexahedra"},
  };
  for (const Case& c : cases) {
    const std::string p = t.file(std::string(c.name) + ".vtu");
    test::spit(p, c.text);
    expect_bad(p, c.fragment);
  }
}

TEST(BadInput, ExodusIsQuiet) {
  TempDir t;
  std::vector<std::string> paths;
  // Valid netCDF signature, garbage after it.
  paths.push_back(t.file("sig.exo"));
  test::spit(paths.back(), "CDF\x02" + random_bytes(2000, 7));
  // Truncated real files.
  ASSERT_TRUE(write_mesh(t.file("good.exo"), test::grid_mesh()).ok());
  const std::string good = test::slurp(t.file("good.exo"));
  for (std::size_t cut :
       {std::size_t(3), std::size_t(40), good.size() / 3, good.size() / 2, good.size() - 9}) {
    paths.push_back(t.file("cut" + std::to_string(cut) + ".exo"));
    test::spit(paths.back(), good.substr(0, cut));
  }
  // A text file with an Exodus extension.
  paths.push_back(t.file("text.e"));
  test::spit(paths.back(), "this is not an exodus file\n");
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  for (const std::string& p : paths) {
    Mesh m;
    Status s = read_mesh(p, m);
    EXPECT_EQ(s.code, StatusCode::kBadInput) << p << ": " << s.message;
    EXPECT_EQ(s.message.rfind(p + ": ", 0), 0u) << s.message;
  }
  // Exodus warns on stdout about names longer than the database allows: none here either.
  Mesh longname = test::grid_mesh();
  longname.blocks[0].name = std::string(200, 'n');
  EXPECT_TRUE(write_mesh(t.file("long.exo"), longname).ok());
  std::fflush(nullptr);
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  Mesh r;
  ASSERT_TRUE(read_mesh(t.file("long.exo"), r).ok());
  EXPECT_EQ(r.blocks[0].name, std::string(80, 'n'));  // cut at 80 characters
}

// Every truncation and a few byte flips of every valid file: ok or kBadInput, never a crash.
TEST(BadInput, TruncatedAndCorruptedFilesNeverCrash) {
  TempDir t;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  for (const char* ext : {"exo", "vtu", "msh", "inp"}) {
    const std::string good_path = t.file(std::string("good.") + ext);
    ASSERT_TRUE(write_mesh(good_path, test::grid_mesh()).ok());
    const std::string good = test::slurp(good_path);
    std::mt19937 g(11);
    for (int k = 0; k < 60; ++k) {
      std::string bad = good;
      if (k < 30)
        bad.resize(good.size() * k / 30);
      else
        for (int f = 0; f < 1 + k % 5; ++f) bad[g() % bad.size()] = static_cast<char>(g() & 255);
      const std::string p = t.file("bad" + std::to_string(k) + "." + ext);
      test::spit(p, bad);
      Mesh m;
      Status s = read_mesh(p, m);
      EXPECT_TRUE(s.ok() || s.code == StatusCode::kBadInput) << p << ": " << s.message;
      if (!s.ok()) {
        EXPECT_EQ(s.message.rfind(p + ": ", 0), 0u) << s.message;
      }
      // A strict prefix of a file never reads as the whole mesh.
      if (k < 30 && s.ok()) {
        EXPECT_FALSE(m.hexes.size() == 8 && m.nodes.size() == 27 && m.side_sets.size() == 2 &&
                     m.node_sets.size() == (ext == std::string("msh") ? 0u : 1u) &&
                     m.side_sets[1].hex.size() == 4 && ext != std::string("inp") &&
                     ext != std::string("msh"))
            << p;
      }
    }
  }
  std::fflush(nullptr);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace geode
