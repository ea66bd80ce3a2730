// bench/improve: local untangling and smoothing (mesher/volume/improve.h) of an n^3 grid of unit
// cubes (default 100^3 = 1M hexes) with `sites` interior nodes displaced (deterministic): half by
// 1.2 edge lengths (their hexes fold), half by 0.45 (poor but mostly valid). Prints the time per bad
// hex, at 1 thread and at `threads`, against the baseline of one full quality pass (hex_quality:
// scaled Jacobian and exact validity of every hex) on the same mesh, and checks that both runs
// give identical coordinates. Usage: geode_bench_improve [n=100] [sites=2000] [threads=2].
// Mesh mode: geode_bench_improve --mesh RAW.exo --cad MODEL [threads=1] [OUT.exo] [KEY=VALUE...]
// runs
// improve_hex_mesh (the defaults of `geode mesh`) on a mesh written by
// `geode mesh MODEL --improve-rounds 0 --allow-invalid -o RAW.exo` (owners are in the Exodus file),
// with the CAD read and imprinted as `geode mesh` does, and prints each round and the time.
// Never run by ctest.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <cstring>
#include <string>

#include "geometry/cad_model.h"
#include "io/mesh_io.h"
#include "mesher/core/hex_table.h"
#include "mesher/core/quality.h"
#include "mesher/volume/improve.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The grid; interior nodes owned by the volume, boundary nodes by nothing (fixed by improve).
geode::Mesh grid(int n) {
  geode::Mesh m;
  m.nodes.reserve(std::size_t(n + 1) * (n + 1) * (n + 1));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const bool in = i > 0 && j > 0 && k > 0 && i < n && j < n && k < n;
        geode::Owner o;
        if (in) o = {geode::OwnerDim::kVolume, 0, 0.0, 0.0};
        m.nodes.add(geode::Vec3(i, j, k), o);
      }
  auto id = [&](int i, int j, int k) { return geode::Index(i + (n + 1) * (j + (n + 1) * k)); };
  m.hexes.reserve(std::size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        geode::Hex h;
        for (int c = 0; c < 8; ++c)
          h[c] = id(i + geode::kHexCornerRef[c][0], j + geode::kHexCornerRef[c][1],
                    k + geode::kHexCornerRef[c][2]);
        m.hexes.push_back(h);
      }
  m.hex_block.assign(m.hexes.size(), 0);
  m.blocks.push_back(geode::Block{1, "grid", 0, "map"});
  return m;
}

// Displaces `sites` interior nodes (a fixed linear congruential sequence).
void perturb(geode::Mesh& m, int n, int sites) {
  std::uint64_t s = 12345;
  auto next = [&s] { s = s * 6364136223846793005ULL + 1442695040888963407ULL; return double(s >> 11) / 9007199254740992.0; };
  for (int q = 0; q < sites; ++q) {
    const int i = 2 + int(next() * (n - 3)), j = 2 + int(next() * (n - 3)), k = 2 + int(next() * (n - 3));
    const geode::Index v = i + (n + 1) * (j + (n + 1) * k);
    geode::Vec3 d(next() - 0.5, next() - 0.5, next() - 0.5);
    d *= (q % 2 ? 0.45 : 1.2) / d.norm();
    m.nodes.set_point(v, m.nodes.point(v) + d);
  }
}

struct Run {
  double seconds = 0.0, cpu = 0.0;  // wall and process CPU time
  geode::ImproveReport rep;
  geode::Status status;
  geode::Mesh mesh;
};

Run run(const geode::Mesh& start, int threads) {
  Run r;
  r.mesh = start;
  geode::Context ctx;
  ctx.threads = threads;
  ctx.log = [](std::string_view l) { std::printf("  %.*s\n", int(l.size()), l.data()); };
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  r.status = geode::improve_hex_mesh(r.mesh, nullptr, geode::ImproveOptions{}, r.rep, ctx);
  r.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  r.seconds = seconds_since(t0);
  return r;
}

// Mesh mode (see the header comment).
// Options overridden by KEY=VALUE arguments after the threads count (rounds, rings, sweeps,
// min_step, min_gain, margin (both stop margins), tmargin, target, start_step, wake,
// untangle_first, stop_if_tangled); the rest are
// `geode mesh`'s.
geode::ImproveOptions mesh_mode_options(int argc, char** argv) {
  // geode mesh's options at its --improve-rounds default (cmd_mesh.cpp)
  geode::ImproveOptions io = geode::mesh_improve_defaults(4);
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = a.substr(0, eq);
    const double v = std::atof(a.c_str() + eq + 1);
    if (k == "rounds") io.max_rounds = int(v);
    else if (k == "rings") io.rings = int(v);
    else if (k == "sweeps") io.optimizer.max_sweeps = int(v);
    else if (k == "min_step") io.optimizer.min_step = v;
    else if (k == "min_gain") io.optimizer.min_gain = v;
    else if (k == "margin") io.stop_margin = io.valid_stop_margin = v;
    else if (k == "tmargin") io.stop_margin = v;  // the margin of rounds with invalid seeds only
    else if (k == "target") io.target_min_sj = v;
    else if (k == "start_step") io.optimizer.start_step = v;
    else if (k == "wake") io.optimizer.wake_steps = v;
    else if (k == "untangle_first") io.untangle_first = v != 0;
    else if (k == "stop_if_tangled") io.stop_if_tangled = v != 0;
    else std::printf("unknown option %s\n", k.c_str());
    std::printf("option %s = %g\n", k.c_str(), v);
  }
  return io;
}

int mesh_mode(const char* mesh_path, const char* cad_path, int threads, const char* out,
              const geode::ImproveOptions& io) {
  geode::Mesh m;
  geode::Status s = geode::read_mesh(mesh_path, m);
  geode::CadModel cad;
  if (s.ok()) s = geode::CadModel::load(cad_path, cad);
  geode::ImprintReport ir;
  if (s.ok()) s = cad.imprint_merge(geode::ImprintOptions{}, ir);
  if (!s.ok()) { std::printf("%s\n", s.message.c_str()); return 2; }
  geode::Context ctx;
  ctx.threads = threads;
  ctx.log = [](std::string_view l) { std::printf("  %.*s\n", int(l.size()), l.data()); };
  geode::ImproveReport rep;
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  s = geode::improve_hex_mesh(m, &cad, io, rep, ctx);
  std::printf("%s: %zu hexes, threads %d: %.3f s wall, %.3f s CPU; bad %d -> %d, invalid %d -> %d, "
              "min SJ %.4f -> %.4f, %d rounds, %d patch hexes, %d visits, %d nodes moved; %s %s\n",
              mesh_path, m.hexes.size(), threads, seconds_since(t0),
              double(std::clock() - c0) / CLOCKS_PER_SEC, rep.bad_before, rep.bad_after,
              rep.invalid_before, rep.invalid_after, rep.min_sj_before, rep.min_sj_after, rep.rounds,
              rep.patch_hexes, rep.visits, rep.nodes_moved, geode::to_string(s.code), s.message.c_str());
  geode::Context qctx;
  const geode::HexQuality q = geode::hex_quality(m, qctx);
  std::printf("hex_quality after: %zu invalid, min SJ %.4f, p1 %.4f, mean %.4f\n", q.invalid,
              q.sj.min, q.sj.p1, q.sj.mean);
  if (out) {
    s = geode::write_mesh(out, m);
    if (!s.ok()) { std::printf("%s\n", s.message.c_str()); return 2; }
  }
  return q.invalid == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 5 && !std::strcmp(argv[1], "--mesh") && !std::strcmp(argv[3], "--cad"))
    return mesh_mode(argv[2], argv[4], argc > 5 ? std::atoi(argv[5]) : 1,
                     argc > 6 && !std::strchr(argv[6], '=') ? argv[6] : nullptr,
                     mesh_mode_options(argc - 6, argv + 6));
  const int n = argc > 1 ? std::atoi(argv[1]) : 100;
  const int sites = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  geode::Mesh m = grid(n);
  perturb(m, n, sites);
  geode::Context qctx;
  qctx.threads = 1;
  auto t0 = Clock::now();
  const geode::HexQuality q0 = geode::hex_quality(m, qctx);
  const double quality_pass = seconds_since(t0);
  std::printf("(wall times; the machine's load makes them noisy, CPU times are given too)\n");
  std::printf("grid %d^3 = %zu hexes, %d displaced nodes: %zu invalid, min SJ %.4f\n", n,
              m.hexes.size(), sites, q0.invalid, q0.sj.min);
  std::printf("baseline: one hex_quality pass (1 thread) %.3f s\n", quality_pass);
  const Run a = run(m, 1), b = run(m, threads);
  for (const Run* r : {&a, &b}) {
    const geode::ImproveReport& p = r->rep;
    std::printf("threads %d: %.3f s wall, %.3f s CPU (%.2f quality passes), %d bad hexes -> %.1f us wall, %.1f us CPU per bad hex; "
                "invalid %d -> %d, min SJ %.4f -> %.4f, %d rounds, %d patch hexes, %d node visits, "
                "%d nodes moved; status %s %s\n",
                r == &a ? 1 : threads, r->seconds, r->cpu, r->seconds / quality_pass, p.bad_before,
                1e6 * r->seconds / std::max(1, p.bad_before),
                1e6 * r->cpu / std::max(1, p.bad_before), p.invalid_before, p.invalid_after,
                p.min_sj_before, p.min_sj_after, p.rounds, p.patch_hexes, p.visits, p.nodes_moved,
                geode::to_string(r->status.code), r->status.message.c_str());
  }
  const bool same = a.mesh.nodes.x == b.mesh.nodes.x && a.mesh.nodes.y == b.mesh.nodes.y &&
                    a.mesh.nodes.z == b.mesh.nodes.z;
  std::printf("speed-up %.2f at %d threads; coordinates identical: %s\n", a.seconds / b.seconds,
              threads, same ? "yes" : "NO");
  const geode::HexQuality q1 = geode::hex_quality(a.mesh, qctx);
  std::printf("hex_quality after: %zu invalid, min SJ %.4f, p1 %.4f\n", q1.invalid, q1.sj.min, q1.sj.p1);
  return same && q1.invalid == 0 ? 0 : 1;
}
