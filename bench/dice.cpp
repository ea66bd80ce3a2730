// bench/dice: dicing throughput against a memcpy of the same output bytes and against Gmsh's
// uniform refinement (`gmsh mesh.msh -refine`, which splits every hex by 2), in one run.
// Usage: geode_bench_dice [--mesh FILE [--cad CAD [--out DICED]]] [--axis 47] [--dice 3]
//                         [--threads 2] [--reps R] [--profile 0|1]
// With --mesh (e.g. a Geode mesh from `geode mesh`) the input is that mesh, else a perturbed grid
// of axis^3 hexes. With --cad the result of dicing with the CAD is checked first: exactly N^3
// times the hexes, every hex valid by the exact test, the boundary nodes on the CAD (1e-6 of the
// diagonal), the topology, geometry and projection times apart; --out writes that diced mesh (for
// ../shared/tools/hexq.py). The timed runs dice without the CAD (no projection). Never run by ctest.
// Dicing into reused arrays and the memcpy of the same bytes into a written destination are
// timed side by side: each repetition runs one after the other, at --threads and at 1 thread,
// and the best wall and CPU time of each is kept, so a loaded machine slows both alike (the
// CPU times are those the machine's other processes do not inflate). --profile 1 only dices
// (reused arrays, R times), for `perf record`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <sys/mman.h>

#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"
#include "mesher/sheet/associate.h"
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
// `cpu`: the process CPU time (all threads, kernel included) of the least of the runs, which the
// other processes on a loaded machine do not inflate as they do the wall time.
double process_cpu_s() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Best wall and CPU seconds of a repeated measurement.
struct Best {
  double wall = 1e30, cpu = 1e30;
  void add(double w, double c) { wall = std::min(wall, w); cpu = std::min(cpu, c); }
};

// One dicing run into `out` (its arrays reused unless the caller cleared it), timed.
// GEODE_BENCH_PHASES set: the dicer's phase log goes to stderr.
void dice_once(const geode::Mesh& m, const geode::DiceTopology& t, int n, int threads,
               geode::Mesh& out, Best& b) {
  geode::DiceOptions o;
  o.copies = n;
  geode::Context ctx;
  ctx.threads = threads;
  if (std::getenv("GEODE_BENCH_PHASES"))
    ctx.log = [](std::string_view l) { std::fprintf(stderr, "%.*s\n", int(l.size()), l.data()); };
  const double c0 = process_cpu_s();
  const auto t0 = Clock::now();
  const geode::Status s = geode::dice(m, t, o, nullptr, out, ctx);
  b.add(seconds_since(t0), process_cpu_s() - c0);
  if (!s.ok()) { std::fprintf(stderr, "dice failed: %s\n", s.message.c_str()); std::exit(3); }
}

// One memcpy of src into the written dst, timed.
void memcpy_once(const std::vector<char>& src, std::vector<char>& dst, Best& b) {
  const double c0 = process_cpu_s();
  const auto t0 = Clock::now();
  std::memcpy(dst.data(), src.data(), src.size());
  b.add(seconds_since(t0), process_cpu_s() - c0);
  volatile char sink = dst[dst.size() / 2];
  (void)sink;
}

// Best of `reps` memcpy of `bytes` into a new anonymous mapping each time (page faults included, as for the dicer's fresh output arrays,
// which glibc gives back to the kernel and maps again; `huge`: with transparent huge pages
// advised over the whole mapping, which the dicer gets only on the 2 MiB-aligned middle of its
// larger arrays).
double time_memcpy(std::size_t bytes, int reps, bool huge = false) {
  std::vector<char> src(bytes, 1);
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return -1;
    if (huge) madvise(m, bytes, MADV_HUGEPAGE);
    char* dst = static_cast<char*>(m);
    const auto t0 = Clock::now();
    std::memcpy(dst, src.data(), bytes);
    best = std::min(best, seconds_since(t0));
    volatile char sink = dst[bytes / 2];
    (void)sink;
    munmap(dst, bytes);
  }
  return best;
}

struct Args {
  std::string mesh, cad, out;
  int axis = 47, n = 3, threads = 2, reps = 0, profile = 0;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--mesh") a.mesh = v;
    else if (k == "--cad") a.cad = v;
    else if (k == "--out") a.out = v;
    else if (k == "--axis") a.axis = std::atoi(v.c_str());
    else if (k == "--dice") a.n = std::atoi(v.c_str());
    else if (k == "--threads") a.threads = std::atoi(v.c_str());
    else if (k == "--reps") a.reps = std::atoi(v.c_str());
    else if (k == "--profile") a.profile = std::atoi(v.c_str());
    else { std::fprintf(stderr, "unknown option %s\n", k.c_str()); std::exit(1); }
  }
  return a;
}

// Dices with the CAD and checks the result (counts, exact validity, distance to the CAD).
bool check_with_cad(const geode::Mesh& in, const std::string& cad_path, int n, int threads,
                    const std::string& out_path) {
  geode::CadModel cad;
  geode::ImprintReport ir;
  geode::ImprintOptions io;
  io.overlap = geode::OverlapPolicy::kKeep;
  if (!geode::CadModel::load(cad_path, cad).ok() || !cad.imprint_merge(io, ir).ok()) {
    std::fprintf(stderr, "cannot load %s\n", cad_path.c_str());
    return false;
  }
  geode::Mesh m = in;
  geode::AssociateOptions ao;
  ao.reference_length = cad.bbox().diagonal();
  if (!geode::associate_cad(m, cad, ao).ok()) return false;
  geode::Context ctx;
  ctx.threads = threads;
  geode::DiceOptions o;
  o.copies = n;
  geode::Mesh out;
  geode::DiceReport rep;
  auto t0 = Clock::now();
  const geode::DiceTopology topo = geode::build_dice_topology(m, ctx);
  const double t_topo = seconds_since(t0);
  t0 = Clock::now();
  if (!geode::dice(m, topo, o, &cad, out, ctx, &rep).ok()) return false;
  const double t = seconds_since(t0);
  const geode::HexQuality hq = geode::hex_quality(out, ctx);
  const geode::Index invalid = static_cast<geode::Index>(hq.invalid);
  const geode::CadCheckReport c = geode::check_cad(out, cad);
  const bool count_ok = out.num_hexes() == n * n * n * m.num_hexes();
  std::printf("with the CAD: %d -> %d hexes (%s %d^3 x), invalid %d, min scaled Jacobian %.4f, "
              "boundary nodes %zu at max %.2e of the diagonal from the CAD, owner errors %zu, "
              "%d projected, %d projection failures\n",
              m.num_hexes(), out.num_hexes(), count_ok ? "exactly" : "NOT", n, invalid,
              hq.sj.min, c.boundary_nodes, c.max_distance,
              c.off_owner, rep.projected, rep.projection_failures);
  std::printf("with the CAD, times: topology %.4f s, geometry (plan, placement, hexes) %.4f s, "
              "owners and projection onto the CAD %.4f s; dice call %.4f s\n",
              t_topo, rep.geometry_s, rep.projection_s, t);
  if (!out_path.empty() && !geode::write_mesh(out_path, out).ok()) {
    std::fprintf(stderr, "cannot write %s\n", out_path.c_str());
    return false;
  }
  return count_ok && invalid == 0 && c.max_distance <= 1e-6 && c.ok();
}

// Gmsh's own time for `-refine` (its "Done refining mesh (Wall ...s" line), -1 if not found.
double gmsh_refine(const geode::Mesh& m, int threads, double& process_s, geode::Index& hexes) {
  const std::string in = "/tmp/geode_bench_dice_in.msh", res = "/tmp/geode_bench_dice_out.msh",
                    log = "/tmp/geode_bench_dice_gmsh.log";
  if (!geode::write_mesh(in, m).ok()) return -1;
  const std::string cmd = "/usr/bin/gmsh " + in + " -refine -v 99 -nt " + std::to_string(threads) +
                          " -o " + res + " > " + log + " 2>&1";
  const auto t0 = Clock::now();
  if (std::system(cmd.c_str()) != 0) return -1;
  process_s = seconds_since(t0);
  geode::Mesh gm;
  hexes = geode::read_mesh(res, gm).ok() ? gm.num_hexes() : 0;
  double wall = -1;
  if (std::FILE* f = std::fopen(log.c_str(), "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (const char* at = std::strstr(line, "Done refining mesh (Wall ")) wall = std::atof(at + 25);
    std::fclose(f);
  }
  return wall;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  geode::Mesh m;
  if (!a.mesh.empty()) {
    if (!geode::read_mesh(a.mesh, m).ok()) { std::fprintf(stderr, "cannot read %s\n", a.mesh.c_str()); return 2; }
  } else {
    m = grid(a.axis);
  }
  const int n = a.n, threads = a.threads;
  if (!a.cad.empty() && !check_with_cad(m, a.cad, n, threads, a.out)) return 3;
  geode::Context ctx;
  ctx.threads = threads;
  auto t0 = Clock::now();
  const geode::DiceTopology topo = geode::build_dice_topology(m, ctx);
  const double t_topo = seconds_since(t0);
  geode::Mesh out;
  const int reps = a.reps > 0 ? a.reps : (m.num_hexes() < 200000 ? 10 : 3);
  if (a.profile) {  // dicing alone, for perf
    Best b;
    for (int r = 0; r < reps; ++r) dice_once(m, topo, n, threads, out, b);
    const double hx = static_cast<double>(out.hexes.size());
    std::printf("profile: %d runs, best %.4f s = %.1f M output hexes/s, CPU %.4f s\n", reps, b.wall,
                hx / b.wall / 1e6, b.cpu);
    return 0;
  }
  Best fresh;  // into fresh output arrays each time
  for (int r = 0; r < reps; ++r) {
    out = geode::Mesh();
    dice_once(m, topo, n, threads, out, fresh);
  }
  const double t_dice = fresh.wall, cpu_fresh = fresh.cpu;
  const std::size_t bytes = output_bytes(out);
  const double t_copy = time_memcpy(bytes, reps);
  const double t_copy_huge = time_memcpy(bytes, reps, true);
  std::vector<char> src(bytes, 1), dst(bytes, 2);
  Best dn, d1, mc;  // side by side: dice at `threads`, memcpy, dice at 1 thread, in turn
  for (int r = 0; r < reps; ++r) {
    dice_once(m, topo, n, threads, out, dn);
    memcpy_once(src, dst, mc);
    dice_once(m, topo, n, 1, out, d1);
  }
  const double hx = static_cast<double>(out.hexes.size());
  std::printf("input %s: %d hexes, dice by %d -> %zu hexes, %d nodes, %.1f MB output, %d threads, "
              "best of %d\n", a.mesh.empty() ? "grid" : a.mesh.c_str(), m.num_hexes(), n,
              out.hexes.size(), out.nodes.size(), bytes / 1e6, threads, reps);
  std::printf("topology (edges, faces, sheets): %.4f s\n", t_topo);
  std::printf("dice, fresh output arrays: %.4f s = %.1f M output hexes/s (with topology: %.1f M/s), "
              "CPU %.4f s\n", t_dice, hx / t_dice / 1e6, hx / (t_dice + t_topo) / 1e6, cpu_fresh);
  std::printf("memcpy of the same %.1f MB into a fresh mapping: %.4f s (with huge pages advised "
              "%.4f s); ratio dice fresh / memcpy fresh %.2f (%.2f against huge pages)\n",
              bytes / 1e6, t_copy, t_copy_huge, t_dice / t_copy, t_dice / t_copy_huge);
  std::printf("side by side, reused output arrays / written destination:\n");
  std::printf("  dice, %d threads: %.4f s = %.1f M output hexes/s; CPU %.4f s = %.1f M per CPU-second\n",
              threads, dn.wall, hx / dn.wall / 1e6, dn.cpu, hx / dn.cpu / 1e6);
  std::printf("  dice, 1 thread:  %.4f s = %.1f M output hexes/s; CPU %.4f s = %.1f M per CPU-second\n",
              d1.wall, hx / d1.wall / 1e6, d1.cpu, hx / d1.cpu / 1e6);
  std::printf("  memcpy (1 thread): %.4f s, CPU %.4f s: the output written at memcpy speed would be "
              "%.1f M hexes/s\n", mc.wall, mc.cpu, hx / mc.wall / 1e6);
  std::printf("  ratio dice / memcpy: wall %.2f at %d threads, %.2f at 1 thread; CPU %.2f at %d "
              "threads, %.2f at 1 thread\n", dn.wall / mc.wall, threads, d1.wall / mc.wall,
              dn.cpu / mc.cpu, threads, d1.cpu / mc.cpu);
  const double t_dice_warm = dn.wall;
  double process = 0;
  geode::Index gh = 0;
  const double g = gmsh_refine(m, threads, process, gh);
  if (g > 0) {
    const double gmsh_rate = gh / g;
    std::printf("gmsh -refine (by 2): %d hexes out, its refinement %.4f s = %.2f M output hexes/s "
                "(whole process with file I/O %.3f s)\n", gh, g, gmsh_rate / 1e6, process);
    std::printf("ratio geode dice / gmsh -refine, output hexes per second: %.1f (fresh), %.1f (reused)\n",
                hx / t_dice / gmsh_rate, hx / t_dice_warm / gmsh_rate);
  } else {
    std::printf("gmsh -refine: not run (no /usr/bin/gmsh, or its timing line was not found)\n");
  }
  return 0;
}
