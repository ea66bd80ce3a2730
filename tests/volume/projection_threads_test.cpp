// CAD projection from several threads at once (issue 5: at --threads 2 `geode mesh` crashed or
// put nodes off the CAD). The same queries are answered sequentially and then by four workers;
// every answer must be bit-for-bit the same. Also the CLI: the same input gives byte-identical
// output at --threads 1 and --threads 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "geometry/cad_model.h"

namespace geode {
namespace {

struct Query {
  Index entity;
  bool face;
  Vec3 p;
  bool hinted;
  double u, v;
};

// Points near every face and curve of the model: on a lattice of the face's parameter box, moved
// off the surface along the normal by a few percent of the model size, half of them with a hint.
std::vector<Query> queries(const CadModel& cad, int per_entity) {
  std::vector<Query> q;
  const double d = 0.02 * cad.bbox().diagonal();
  for (Index f = 0; f < cad.num_faces(); ++f) {
    const auto r = cad.face_range(f);
    for (int i = 0; i < per_entity; ++i) {
      const double s = (i + 0.37) / per_entity, t = std::fmod(0.61803 * (i + 1), 1.0);
      const double u = r[0].lo + s * (r[0].hi - r[0].lo), v = r[1].lo + t * (r[1].hi - r[1].lo);
      const FaceEval e = cad.eval_face(f, u, v);
      const double off = (i % 3 - 1) * d;
      q.push_back({f, true, e.p + off * e.normal, i % 2 == 0, u + 0.01 * (r[0].hi - r[0].lo), v});
    }
  }
  for (Index c = 0; c < cad.num_curves(); ++c) {
    const ParamRange r = cad.curve_range(c);
    for (int i = 0; i < per_entity; ++i) {
      const double t = r.lo + (i + 0.5) / per_entity * (r.hi - r.lo);
      const Vec3 p = cad.eval_curve(c, t).p + Vec3(0.3, -0.2, 0.1) * d * (i % 2);
      q.push_back({c, false, p, i % 2 == 1, t, 0});
    }
  }
  return q;
}

Projection answer(const CadModel& cad, const Query& q) {
  if (q.face)
    return q.hinted ? cad.project_to_face(q.entity, q.p, std::array<double, 2>{q.u, q.v})
                    : cad.project_to_face(q.entity, q.p);
  return q.hinted ? cad.project_to_curve(q.entity, q.p, q.u) : cad.project_to_curve(q.entity, q.p);
}

void expect_thread_safe(const std::string& path) {
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok()) << path;
  ImprintReport rep;
  ASSERT_TRUE(cad.imprint_merge({}, rep).ok()) << path;
  const std::vector<Query> q = queries(cad, 60);
  std::vector<Projection> seq(q.size()), par(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) seq[i] = answer(cad, q[i]);
  for (int rep_run = 0; rep_run < 3; ++rep_run) {
    tbb::task_arena arena(4);
    arena.execute([&] {
      tbb::parallel_for(std::size_t(0), q.size(), [&](std::size_t i) { par[i] = answer(cad, q[i]); });
    });
    std::size_t differ = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (par[i].ok != seq[i].ok || !(par[i].p == seq[i].p) || par[i].u != seq[i].u ||
          par[i].v != seq[i].v)
        if (differ++ < 3)
          ADD_FAILURE() << path << ": query " << i << " (" << (q[i].face ? "face " : "curve ")
                        << q[i].entity << ") differs: distance " << seq[i].distance << " vs "
                        << par[i].distance;
    EXPECT_EQ(differ, 0u) << path << " run " << rep_run << ", " << q.size() << " queries";
  }
}

TEST(ProjectionThreads, SampleAssemblyAnswersAreTheSameOnFourThreads) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/assembly3.step";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not built";
  expect_thread_safe(path);
}

TEST(ProjectionThreads, SharedModelsAnswersAreTheSameOnFourThreads) {
  for (const char* m : {"sg1_revolved.stp", "bent_pipe.brep", "cube_iges_faces.igs"}) {
    const std::string path = std::string(GEODE_MODELS_DIR) + "/" + m;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
    expect_thread_safe(path);
  }
}

// CadQuery::project_to_*_local (the optimizer's trial projection): where it succeeds it is bit for
// bit the hinted full projection; it succeeds on most near, hinted queries, and fails for a point
// pushed well beyond the face's trim (where the full projection lands on the boundary instead).
TEST(ProjectionLocal, IsTheWarmStartOfTheFullProjectionOrFails) {
  const std::string path = std::string(GEODE_SAMPLE_DIR) + "/assembly3.step";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not built";
  CadModel cad;
  ASSERT_TRUE(CadModel::load(path, cad).ok());
  ImprintReport rep;
  ASSERT_TRUE(cad.imprint_merge({}, rep).ok());
  std::size_t ok = 0, n = 0;
  for (const Query& q : queries(cad, 40)) {
    const std::array<double, 2> uv{q.u, q.v};
    const Projection loc = q.face ? cad.project_to_face_local(q.entity, q.p, uv)
                                  : cad.project_to_curve_local(q.entity, q.p, q.u);
    const Projection full = q.face ? cad.project_to_face(q.entity, q.p, uv)
                                   : cad.project_to_curve(q.entity, q.p, q.u);
    ++n;
    if (!loc.ok) continue;
    ++ok;
    EXPECT_TRUE(loc.p == full.p && loc.u == full.u && loc.v == full.v)
        << (q.face ? "face " : "curve ") << q.entity << ": local " << loc.distance << " full "
        << full.distance;
  }
  EXPECT_GT(ok, n / 2) << ok << " of " << n << " local projections succeeded";
  // Beyond the trim: from a point of a planar face's boundary, 30% of the diagonal further out
  // along the face (away from its centre) the local projection must fail.
  const double diag = cad.bbox().diagonal();
  std::size_t beyond = 0, refused = 0;
  for (Index f = 0; f < cad.num_faces(); ++f) {
    const auto r = cad.face_range(f);
    const FaceEval c = cad.eval_face(f, 0.5 * (r[0].lo + r[0].hi), 0.5 * (r[1].lo + r[1].hi));
    if (c.duu.norm() + c.dvv.norm() + c.duv.norm() > 0) continue;  // planar faces only
    const FaceEval e = cad.eval_face(f, r[0].hi, r[1].hi);
    const Vec3 out = e.p + 0.3 * diag * (e.p - c.p).normalized();
    ++beyond;
    refused += !cad.project_to_face_local(f, out, {r[0].hi, r[1].hi}).ok;
  }
  EXPECT_GT(beyond, 0u);
  EXPECT_EQ(refused, beyond);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The whole pipeline, twice: --threads 1 and --threads 2 must write the same bytes.
TEST(ProjectionThreads, MeshIsByteIdenticalAtOneAndTwoThreads) {
  // The sample cylinder with one improvement round: every threaded stage runs (surface,
  // improvement, checks) in seconds; the sample assembly (checked the same way by hand: identical
  // .vtu at 5000 target hexes) takes minutes.
  const std::string in = std::string(GEODE_SAMPLE_DIR) + "/cylinder.step";
  if (!std::filesystem::exists(in)) GTEST_SKIP() << in << " not built";
  const std::string dir = testing::TempDir();
  std::string out[2];
  for (int t = 1; t <= 2; ++t) {
    out[t - 1] = dir + "/geode_threads" + std::to_string(t) + ".vtu";
    const std::string cmd = std::string("SOURCE_DATE_EPOCH=0 ") + GEODE_EXE + " mesh " + in +
                            " -o " + out[t - 1] + " --hexes 2000 --improve-rounds 1 --threads " +
                            std::to_string(t) +
                            " --json " + out[t - 1] + ".json 2>/dev/null";
    const int rc = std::system(cmd.c_str());
    ASSERT_EQ(WEXITSTATUS(rc), 0) << cmd;
  }
  const std::string a = slurp(out[0]), b = slurp(out[1]);
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "the .vtu at --threads 1 and --threads 2 differ";
}

}  // namespace
}  // namespace geode
