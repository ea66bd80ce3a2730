// Helpers of the analyst tests: run a shell command with captured output, find the system Python
// that has meshio and gmsh, find optional programs (chromium, freecadcmd), and small meshes.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesher/core/mesh.h"
#include "tests/cli/run_geode.h"

namespace geode::test {

// Runs `cmd` through the shell with stdout and stderr captured into files of `dir`.
inline RunResult run_shell(const std::string& cmd, const std::filesystem::path& dir,
                           const std::string& tag = "tool") {
  const auto out = dir / (tag + "_stdout.txt"), err = dir / (tag + "_stderr.txt");
  const std::string full = cmd + " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string());
  const int st = std::system(full.c_str());
  RunResult r;
  if (WIFEXITED(st)) r.exit_code = WEXITSTATUS(st);
  else if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// An executable on PATH (or an absolute path that exists), else "".
inline std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return std::filesystem::exists(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  for (std::size_t a = 0; a <= p.size();) {
    std::size_t b = p.find(':', a);
    if (b == std::string::npos) b = p.size();
    const std::filesystem::path c = std::filesystem::path(p.substr(a, b - a)) / name;
    if (!c.empty() && std::filesystem::exists(c)) return c.string();
    a = b + 1;
  }
  return "";
}

// The first Python that imports all of `modules` (the Debian python3 has python3-meshio and
// python3-gmsh; a pyenv python3 earlier on PATH may not), else "".
inline std::string python_with(const std::string& modules, const std::filesystem::path& dir) {
  for (const std::string py : {"/usr/bin/python3", "python3"}) {
    if (find_program(py).empty()) continue;
    if (run_shell(shell_quote(py) + " -c " + shell_quote("import " + modules), dir, "probe")
            .exit_code == 0)
      return py;
  }
  return "";
}

inline std::string data_path(const std::string& name) {
  return (std::filesystem::path(GEODE_TEST_DATA) / name).string();
}

// Chromium (Debian `chromium`), else "".
inline std::string find_chromium() {
  const std::string c = find_program("chromium");
  return c.empty() ? find_program("chromium-browser") : c;
}

// An HTML report opened in headless Chromium (software WebGL) and screenshot.
struct Rendered {
  RunResult run;
  std::string drew;                 // the page's "geode-report: drew N faces" console line
  std::vector<std::string> others;  // every other console message of the page
  nlohmann::json pixels;            // png_stats.py of the view area (top 1200 x 520 of the page)
};

inline Rendered render_in_chromium(const std::string& chromium, const std::string& html,
                                   const std::filesystem::path& dir) {
  Rendered out;
  const std::string shot = (dir / "shot.png").string();
  const std::string cmd = "timeout 120 " + shell_quote(chromium) +
                          " --headless --no-sandbox --hide-scrollbars --window-size=1200,900"
                          " --virtual-time-budget=10000 --enable-logging=stderr --v=0"
                          " --enable-unsafe-swiftshader"  // software WebGL without a deprecation warning
                          " --user-data-dir=" + shell_quote((dir / "profile").string()) +
                          " --screenshot=" + shell_quote(shot) + " " + shell_quote("file://" + html);
  out.run = run_shell(cmd, dir, "chromium");
  if (out.run.exit_code != 0 || !std::filesystem::exists(shot)) return out;
  // Every console message is logged on a line with ":CONSOLE"; the page logs exactly one.
  std::istringstream lines(out.run.err);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find(":CONSOLE") == std::string::npos) continue;
    if (line.find("geode-report: drew") != std::string::npos) out.drew = line;
    // GL driver notes from the GPU process (e.g. "GPU stall due to ReadPixels" while the
    // screenshot is read), not messages of the page.
    else if (line.find("] \"[.WebGL-") == std::string::npos) out.others.push_back(line);
  }
  const std::string py = python_with("zlib", dir);
  if (py.empty()) return out;
  const std::string stats = (dir / "stats.json").string();
  const RunResult p = run_shell(shell_quote(py) + " " + shell_quote(data_path("png_stats.py")) +
                                    " " + shell_quote(shot) + " " + shell_quote(stats) +
                                    " 0 120 1200 640", dir, "png");
  if (p.exit_code == 0) out.pixels = nlohmann::json::parse(slurp(stats), nullptr, false);
  return out;
}

// An nx x ny x nz grid of unit-size hexes in [0, nx] x [0, ny] x [0, nz], in two blocks split at
// x = nx / 2 (block ids 1 and 2), nodes owned by nothing (OwnerDim::kNone).
inline Mesh box_grid(int nx, int ny, int nz) {
  Mesh m;
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.nodes.add(Vec3(i, j, k));
  m.blocks = {{1, "left", 0, "test"}, {2, "right", 1, "test"}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
        m.hex_block.push_back(2 * i < nx ? 0 : 1);
      }
  return m;
}

}  // namespace geode::test
