// Geode on an inline box boundary (no CAD): one conformal, watertight all-hex mesh, 26 hexes per
// boundary quad and 4 per tet, every hex valid by the exact test, the boundary of the result the
// 2x2 dicing of the input quads, the volume that of the box.
#include "mesher/volume/geode/mesh_volume_geode.h"

#include <gtest/gtest.h>

#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/volume/geode/template.h"
#include "mesher/volume/improve.h"
#include "tests/volume/box_surface.h"

namespace geode {
namespace {

TEST(MeshVolumeGeode, BoxIsConformalValidAndFillsTheBox) {
  const Mesh b = test::box_surface(3, 2, 1.5, 6, 4, 3);
  Mesh out;
  GeodeVolumeReport rep;
  std::vector<std::string> stages;
  GeodeStageHook hook;
  hook.done = [&](const std::string& s, const Mesh*, const TetMeshOutput*) { stages.push_back(s); };
  const Status s = mesh_volume_geode(b, transition_template(0), nullptr, 0, {}, out, rep, hook);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(stages, (std::vector<std::string>{"necklace", "tets", "diced"}));
  EXPECT_EQ(out.num_hexes(), 26 * b.num_quads() + 4 * rep.tets);
  const ConformityReport c = check_conformity(out);
  EXPECT_TRUE(c.ok()) << c.duplicate_nodes << " dup, " << c.nonmanifold_faces << " nonmanifold";
  const WatertightReport w = check_watertight(out);
  EXPECT_TRUE(w.ok());
  EXPECT_EQ(w.faces, 4u * b.quads.size());  // the boundary is the 2x2 dicing of the quads
  // Improvement (no CAD: the boundary stays fixed) leaves every hex valid.
  Index bad_template = 0;
  for (Index h = 0; h < rep.assemble.template_hexes; ++h) bad_template += !hex_valid_exact(out.hex_points(h));
  Index bad_tet = 0;
  for (Index h = rep.assemble.template_hexes; h < out.num_hexes(); ++h) bad_tet += !hex_valid_exact(out.hex_points(h));
  EXPECT_EQ(bad_tet, 0);  // a positive tet dices into valid hexes
  ImproveReport ir;
  const Status is = improve_hex_mesh(out, nullptr, {}, ir);
  EXPECT_TRUE(is.ok()) << is.message << " (" << bad_template << " template hexes invalid before)";
  const HexQuality q = hex_quality(out);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_NEAR(q.volume, 3 * 2 * 1.5, 1e-9);
  // Side sets: one per box face, 4 sides per input quad.
  ASSERT_EQ(out.side_sets.size(), 6u);
  std::size_t sides = 0;
  for (const SideSet& ss : out.side_sets) sides += ss.hex.size();
  EXPECT_EQ(sides, 4 * b.quads.size());
}

}  // namespace
}  // namespace geode
