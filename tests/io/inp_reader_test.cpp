// Abaqus: the C3D8 face numbers of our side sets (checked against the manual's face table and
// against the geometry of a written file), and generic input files as other tools write them.
#include <gtest/gtest.h>

#include <set>

#include "io/abaqus_faces.h"
#include "io/mesh_io.h"
#include "tests/io/test_meshes.h"

namespace geode {
namespace {

using test::TempDir;

// Abaqus Analysis User's Guide, C3D8 faces, 1-based corners, copied literally.
const int kManual[6][4] = {{1, 2, 3, 4}, {5, 8, 7, 6}, {1, 5, 6, 2},
                           {2, 6, 7, 3}, {3, 7, 8, 4}, {4, 8, 5, 1}};

TEST(AbaqusFaces, TableMatchesTheManualAndHexTable) {
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(io::kAbaqusC3D8Faces[k][j], kManual[k][j] - 1);
  for (int s = 0; s < 6; ++s) {
    std::set<int> ours(kHexFaces[s].begin(), kHexFaces[s].end());
    const int k = io::kAbaqusFaceOfSide[s] - 1;
    std::set<int> abaqus;
    for (int j = 0; j < 4; ++j) abaqus.insert(kManual[k][j] - 1);
    EXPECT_EQ(ours, abaqus) << "side " << s;
    EXPECT_EQ(io::kSideOfAbaqusFace[k], s);
  }
}

// Reads the *SURFACE lines of a written file and checks, with the manual's table, that the
// corners of each (element, S<k>) lie on the plane the side set stands for.
TEST(AbaqusFaces, WrittenSurfacesLieOnTheirPlanes) {
  TempDir t;
  const Mesh m = test::grid_mesh();
  ASSERT_TRUE(write_mesh(t.file("g.inp"), m).ok());
  const std::string text = test::slurp(t.file("g.inp"));
  for (const char* name : {"face3", "face12"}) {
    const std::size_t at = text.find(std::string("*SURFACE, TYPE=ELEMENT, NAME=") + name + "\n");
    ASSERT_NE(at, std::string::npos) << name;
    std::size_t pos = text.find('\n', at) + 1;
    int lines = 0;
    while (pos < text.size() && text[pos] != '*') {
      const std::size_t end = text.find('\n', pos);
      const std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      const int elem = std::stoi(line.substr(0, line.find(',')));
      const int face = line[line.find('S') + 1] - '0';
      for (int j = 0; j < 4; ++j) {
        const Vec3 p = m.nodes.point(m.hexes[elem - 1][kManual[face - 1][j] - 1]);
        if (std::string(name) == "face3")
          EXPECT_EQ(p.x(), 0.0) << line;  // x = 0
        else
          EXPECT_NEAR(p.z(), M_PI, 1e-12) << line;  // z = max
      }
      ++lines;
    }
    EXPECT_EQ(lines, 4) << name;
  }
}

TEST(InpReader, GenericFile) {
  TempDir t;
  const std::string p = t.file("generic.inp");
  // Lower-case keywords, a PART wrapper, C3D8R, continuation lines, GENERATE sets, a surface on an
  // elset, node ids not starting at 1, comments and blank lines.
  test::spit(p,
             "*Heading\n** a comment\n*Part, name=PART-1\n*Node\n"
             "101, 0., 0., 0.\n102, 1., 0., 0.\n103, 1., 1., 0.\n104, 0., 1., 0.\n"
             "105, 0., 0., 1.\n106, 1., 0., 1.\n107, 1., 1., 1.\n108, 0., 1., 1.\n"
             "109, 2., 0., 0.\n110, 2., 1., 0.\n111, 2., 0., 1.\n112, 2., 1., 1.E+00\n\n"
             "*element, type=C3D8R, elset=Steel\n7, 101, 102, 103, 104,\n105, 106, 107, 108\n"
             "*ELEMENT, TYPE=C3D8, ELSET=alu\n9, 102, 109, 110, 103, 106, 111, 112, 107\n"
             "*Elset, elset=TOPS, generate\n7, 9, 2\n"
             "*Nset, nset=BASE, generate\n101, 104, 1\n"
             "*Nset, nset=more\nBASE, 109\n"
             "*Surface, type=ELEMENT, name=Top\nTOPS, S2\n"
             "*Surface, name=Side\n9, S4\n"
             "*End Part\n*Material, name=STEEL\n*Elastic\n210000., 0.3\n");
  Mesh m;
  Status s = read_mesh(p, m);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(m.nodes.size(), 12);
  ASSERT_EQ(m.num_hexes(), 2);
  EXPECT_EQ(m.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.hexes[1], (Hex{1, 8, 9, 2, 5, 10, 11, 6}));
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].name, "Steel");
  EXPECT_EQ(m.blocks[1].name, "alu");
  EXPECT_EQ(m.hex_block, (std::vector<Index>{0, 1}));
  ASSERT_EQ(m.side_sets.size(), 2u);
  EXPECT_EQ(m.side_sets[0].name, "Top");
  EXPECT_EQ(m.side_sets[0].hex, (std::vector<Index>{0, 1}));
  EXPECT_EQ(m.side_sets[0].side, (std::vector<std::int8_t>{5, 5}));  // S2 is z = 1, our side 5
  EXPECT_EQ(m.side_sets[1].side, (std::vector<std::int8_t>{1}));     // S4 is x = max, side 1
  ASSERT_EQ(m.node_sets.size(), 2u);
  EXPECT_EQ(m.node_sets[0].nodes, (std::vector<Index>{0, 1, 2, 3}));
  EXPECT_EQ(m.node_sets[1].nodes, (std::vector<Index>{0, 1, 2, 3, 8}));
  EXPECT_EQ(m.nodes.z[11], 1.0);
}

TEST(InpReader, LabelsAreValidAndUnique) {
  TempDir t;
  Mesh m = test::grid_mesh();
  m.blocks[0].name = "3 bad name!";
  m.blocks[1].name = "3 bad name?";
  ASSERT_TRUE(write_mesh(t.file("l.inp"), m).ok());
  const std::string text = test::slurp(t.file("l.inp"));
  EXPECT_NE(text.find("ELSET=BLOCK1_3_bad_name_\n"), std::string::npos) << text.substr(0, 3000);
  EXPECT_NE(text.find("ELSET=BLOCK7_3_bad_name_\n"), std::string::npos);
  Mesh r;
  ASSERT_TRUE(read_mesh(t.file("l.inp"), r).ok());
  EXPECT_EQ(r.blocks[0].name, "3 bad name!");  // restored from the **geode comment
  EXPECT_EQ(r.blocks[1].id, 7);
}

}  // namespace
}  // namespace geode
