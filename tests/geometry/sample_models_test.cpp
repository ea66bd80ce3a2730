// write_sample_models: every file written, byte-identical across runs (fixed STEP time stamp),
// and readable back.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "geometry/sample_models.h"
#include "tests/geometry/test_util.h"

namespace geode {
namespace {

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

TEST(SampleModels, DeterministicAndReadable) {
  const auto base = std::filesystem::temp_directory_path() / "geode_sample_models_test";
  std::filesystem::remove_all(base);
  std::vector<std::string> first, second;
  ASSERT_TRUE(write_sample_models((base / "a").string(), &first).ok());
  ASSERT_TRUE(write_sample_models((base / "b").string(), &second).ok());
  // ring_shaft.step (issue 6), cylinder_stack.step (750c7ec), ceiling_block.step and
  // boss_block.step (issue 6), boss_plate.step (review B9 of session 13) added
  ASSERT_EQ(first.size(), 12u);
  ASSERT_EQ(second.size(), 12u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    const std::string a = slurp(first[i]), b = slurp(second[i]);
    EXPECT_GT(a.size(), 1000u) << first[i];
    EXPECT_TRUE(a == b) << first[i] << " differs between runs";
    EXPECT_NE(a.find("AUTOMOTIVE_DESIGN"), std::string::npos) << "not AP214: " << first[i];
    CadModel m = test::load_ok(first[i]);
    EXPECT_GE(m.num_volumes(), 1);
  }
  EXPECT_NE(slurp((base / "a" / "assembly3.step").string()).find("PRODUCT('block'"), std::string::npos);
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace geode
