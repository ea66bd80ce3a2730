// bench/dice: dicing throughput against a memcpy of the same output bytes and against Gmsh's
// uniform refinement (`gmsh mesh.msh -refine`, which splits every hex by 2), in one run.
// Usage: geode_bench_dice [hexes_per_axis=47] [N=3] [threads=2]. Never run by ctest.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "mesher/core/hex_table.h"
#include "mesher/sheet/dice.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// An n^3 grid of unit cubes with every interior node moved a little (deterministic).
geode::Mesh grid(int n) {
  geode::Mesh m;
  auto id = [&](int i, int j, int k) { return geode::Index(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool in = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        const double d = in ? 0.1 * std::sin(1.3 * i + 2.1 * j + 0.7 * k) : 0.0;
        m.nodes.add(geode::Vec3(i + d, j - d, k + 0.5 * d));
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        geode::Hex h;
        for (int c = 0; c < 8; ++c)
          h[c] = id(i + geode::kHexCornerRef[c][0], j + geode::kHexCornerRef[c][1],
                    k + geode::kHexCornerRef[c][2]);
        m.hexes.push_back(h);
        m.hex_block.push_back(0);
      }
  geode::Block b;
  b.id = 1;
  b.name = "grid";
  m.blocks = {b};
  return m;
}

std::size_t output_bytes(const geode::Mesh& m) {
  const std::size_t per_node = 3 * sizeof(double) + sizeof(geode::OwnerDim) + sizeof(geode::Index) +
                               2 * sizeof(double);
  return m.hexes.size() * (sizeof(geode::Hex) + sizeof(geode::Index)) + m.nodes.x.size() * per_node;
}

// Best of `reps` dicing runs (topology prebuilt), seconds.
// fresh: each run writes into new arrays (page faults included); else the output arrays of the
// previous run are reused (as when dicing repeatedly into one mesh).
double time_dice(const geode::Mesh& m, const geode::DiceTopology& t, int n, int threads,
                 geode::Mesh& out, int reps, bool fresh = true) {
  geode::DiceOptions o;
  o.copies = n;
  geode::Context ctx;
  ctx.threads = threads;
  if (std::getenv("GEODE_BENCH_PHASES"))
    ctx.log = [](std::string_view l) { std::fprintf(stderr, "%.*s\n", int(l.size()), l.data()); };
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    if (fresh) out = geode::Mesh();
    const auto t0 = Clock::now();
    geode::Status s = geode::dice(m, t, o, nullptr, out, ctx);
    const double dt = seconds_since(t0);
    if (!s.ok()) { std::fprintf(stderr, "dice failed: %s\n", s.message.c_str()); std::exit(3); }
    best = std::min(best, dt);
  }
  return best;
}

// Best of `reps` memcpy of `bytes`: into a destination already written (warm) or, fresh, into a
// newly allocated one (page faults included, 4 KiB pages as malloc gives them).
double time_memcpy(std::size_t bytes, int reps, bool fresh) {
  std::vector<char> src(bytes, 1);
  double best = 1e30;
  char* warm = fresh ? nullptr : static_cast<char*>(std::malloc(bytes));
  if (warm) std::memcpy(warm, src.data(), bytes);
  for (int r = 0; r < reps; ++r) {
    char* dst = fresh ? static_cast<char*>(std::malloc(bytes)) : warm;
    const auto t0 = Clock::now();
    std::memcpy(dst, src.data(), bytes);
    best = std::min(best, seconds_since(t0));
    volatile char sink = dst[bytes / 2];
    (void)sink;
    if (fresh) std::free(dst);
  }
  std::free(warm);
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int axis = argc > 1 ? std::atoi(argv[1]) : 47;
  const int n = argc > 2 ? std::atoi(argv[2]) : 3;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  const geode::Mesh m = grid(axis);
  geode::Context ctx;
  ctx.threads = threads;
  auto t0 = Clock::now();
  const geode::DiceTopology topo = geode::build_dice_topology(m, ctx);
  const double t_topo = seconds_since(t0);
  geode::Mesh out;
  const double t_dice = time_dice(m, topo, n, threads, out, 3, true);
  const double t_dice_warm = time_dice(m, topo, n, threads, out, 3, false);
  const std::size_t bytes = output_bytes(out);
  const double t_copy = time_memcpy(bytes, 3, true);
  const double t_copy_warm = time_memcpy(bytes, 3, false);
  std::printf("input %d hexes, dice by %d -> %zu hexes, %d nodes, %.1f MB output, %d threads\n",
              m.num_hexes(), n, out.hexes.size(), out.nodes.size(), bytes / 1e6, threads);
  std::printf("topology (edges, faces, sheets): %.4f s\n", t_topo);
  const double hx = static_cast<double>(out.hexes.size());
  std::printf("dice, fresh output arrays: %.4f s = %.1f M output hexes/s (with topology: %.1f M/s)\n",
              t_dice, hx / t_dice / 1e6, hx / (t_dice + t_topo) / 1e6);
  std::printf("dice, reused output arrays: %.4f s = %.1f M output hexes/s\n", t_dice_warm,
              hx / t_dice_warm / 1e6);
  std::printf("memcpy of the same %.1f MB: fresh destination %.4f s, written destination %.4f s\n",
              bytes / 1e6, t_copy, t_copy_warm);
  std::printf("dice / memcpy time: fresh %.2f, reused %.2f\n", t_dice / t_copy,
              t_dice_warm / t_copy_warm);
  if (std::FILE* g = std::fopen("/usr/bin/gmsh", "r")) {
    std::fclose(g);
    const std::string in = "/tmp/geode_bench_dice_in.msh", res = "/tmp/geode_bench_dice_out.msh";
    if (!geode::write_mesh(in, m).ok()) return 2;
    geode::Mesh out2;
    const double t_dice2 = time_dice(m, topo, 2, threads, out2, 3);
    t0 = Clock::now();
    geode::Mesh read_back;
    geode::read_mesh(in, read_back);
    geode::Mesh diced;
    geode::DiceOptions o2;
    geode::dice(read_back, o2, nullptr, diced, ctx);
    geode::write_mesh(res, diced);
    const double t_ours_files = seconds_since(t0);
    const std::string cmd = "/usr/bin/gmsh " + in + " -refine -o " + res + " -nt " +
                            std::to_string(threads) + " > /dev/null 2>&1";
    t0 = Clock::now();
    const int rc = std::system(cmd.c_str());
    const double t_gmsh = seconds_since(t0);
    geode::Mesh gm;
    geode::read_mesh(res, gm);
    std::printf("gmsh -refine (by 2, whole process with file I/O): %.3f s, rc %d, %d hexes out\n",
                t_gmsh, rc, gm.num_hexes());
    std::printf("geode dice by 2: %.4f s in memory (gmsh / geode = %.1f); read + topology + dice + "
                "write .msh: %.3f s (gmsh / geode = %.2f)\n",
                t_dice2, t_gmsh / t_dice2, t_ours_files, t_gmsh / t_ours_files);
  }
  return 0;
}
