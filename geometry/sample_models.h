// The project's own sample geometry, built with OCCT and written as STEP (models/CMakeLists.txt
// runs the generator at build time).
#pragma once
#include <string>
#include <vector>

#include "mesher/core/status.h"

namespace geode {

// Writes into dir: box_hole.step (box with a through-hole), cylinder.step, l_bracket.step,
// cube_circles.step (a cube with circles imprinted on its faces), square_duct.step (square section
// swept along a bent path), cone.step, assembly3.step (three touching parts with product names),
// cylinder_stack.step (three stacked touching cylinders), ceiling_block.step (a cylinder with a
// cone-shaped cavity from below, its ceiling just under the top: a multisweep), boss_block.step (a
// cylinder with a boss off its axis on the top: swept from the bottom, imprinted with the boss's
// foot), boss_plate.step (boss_block on a plate that shares its bottom: not imprinted).
Status write_sample_models(const std::string& dir, std::vector<std::string>* written = nullptr);

}  // namespace geode
