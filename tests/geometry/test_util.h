// Shared helpers of the geometry tests: where the models are, loading with a readable failure.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "geometry/cad_model.h"

namespace geode::test {

inline std::string models_dir() { return GEODE_MODELS_DIR; }
inline std::string sample(const std::string& name) { return std::string(GEODE_SAMPLE_DIR) + "/" + name; }
inline std::string data(const std::string& name) { return std::string(GEODE_TEST_DATA) + "/" + name; }
inline std::string shared(const std::string& name) { return models_dir() + "/" + name; }
inline bool exists(const std::string& p) { return std::filesystem::exists(p); }

// Writes `text` to a fresh file in the test's temporary folder and returns its path.
inline std::string temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "geode_geometry_tests";
  std::filesystem::create_directories(dir);
  const std::string p = (dir / name).string();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Loads or fails the test with the loader's message.
inline CadModel load_ok(const std::string& path) {
  CadModel m;
  Status s = CadModel::load(path, m);
  EXPECT_TRUE(s.ok()) << s.message;
  return m;
}

inline Index first_face_of_type(const CadModel& m, SurfaceType t) {
  for (Index f = 0; f < m.num_faces(); ++f)
    if (m.faces()[f].type == t) return f;
  return kNone;
}

}  // namespace geode::test

#define GEODE_REQUIRE_FILE(path) \
  if (!geode::test::exists(path)) GTEST_SKIP() << "model not present: " << (path)
