// `geode mesh MODEL -o OUT --json - EXTRA...` in a child process, with its JSON summary parsed
// (shared by the CLI tests of routing and of the toolbox options).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/run_geode.h"

namespace geode::test {

struct MeshRun {
  int exit_code = -1;
  std::string err;
  nlohmann::json j;  // null when nothing (or no JSON) was printed
};

inline MeshRun mesh(const std::string& model, const std::filesystem::path& out,
                    std::vector<std::string> extra) {
  std::vector<std::string> args = {"mesh", model, "-o", out.string(), "--json", "-"};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = run_geode(args, out.parent_path());
  MeshRun m;
  m.exit_code = r.exit_code;
  m.err = r.err;
  if (!r.out.empty() && r.out.front() == '{') m.j = nlohmann::json::parse(r.out);
  return m;
}

}  // namespace geode::test
