// Shared by tests/volume_map and tests/volume_sweep: a structured box surface built inline, and a
// CAD model from GEODE_MODELS_DIR loaded and surface-meshed (mesh_surfaces.h), the input of the
// map and sweep schemes.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/cad_model.h"
#include "mesher/core/mesh.h"
#include "mesher/surface/mesh_surfaces.h"

namespace geode::test {

// The boundary of an I x J x K grid on [0, I h] x [0, J h] x [0, K h] with the cells listed by
// `keep(i, j, k)` (a union of unit boxes), quads outward.
template <class Keep>
void lattice_surface(int I, int J, int K, double h, Keep keep, Nodes& nodes, std::vector<Quad>& quads) {
  auto id = [&](int i, int j, int k) { return i + (I + 1) * (j + (J + 1) * k); };
  nodes = Nodes{};
  for (int k = 0; k <= K; ++k)
    for (int j = 0; j <= J; ++j)
      for (int i = 0; i <= I; ++i) nodes.add(Vec3(i * h, j * h, k * h));
  auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < I && j < J && k < K && keep(i, j, k);
  };
  quads.clear();
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < J; ++j)
      for (int i = 0; i < I; ++i) {
        if (!in(i, j, k)) continue;
        // kHexFaces (outward), hex corners in VTK order.
        const Index c[8] = {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const int f[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}, {0, 3, 2, 1}, {4, 5, 6, 7}};
        const int nb[6][3] = {{0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0, -1}, {0, 0, 1}};
        for (int s = 0; s < 6; ++s)
          if (!in(i + nb[s][0], j + nb[s][1], k + nb[s][2]))
            quads.push_back({c[f[s][0]], c[f[s][1]], c[f[s][2]], c[f[s][3]]});
      }
}

// A CadQuery that knows only that volume 0 is bounded by faces 0..n-1 (for schemes that read the
// surface mesh and need no evaluation).
class FacesOnlyCad : public CadQuery {
 public:
  explicit FacesOnlyCad(Index faces) : faces_(faces) {}
  Index num_vertices() const override { return 0; }
  Index num_curves() const override { return 0; }
  Index num_faces() const override { return faces_; }
  Index num_volumes() const override { return 1; }
  Vec3 vertex_point(Index) const override { return Vec3::Zero(); }
  ParamRange curve_range(Index) const override { return {}; }
  CurveEval eval_curve(Index, double) const override { return {}; }
  Projection project_to_curve(Index, const Vec3&, std::optional<double>) const override { return {}; }
  std::array<ParamRange, 2> face_range(Index) const override { return {}; }
  FaceEval eval_face(Index, double, double) const override { return {}; }
  Projection project_to_face(Index, const Vec3& p, std::optional<std::array<double, 2>>) const override {
    Projection r;
    r.ok = true;
    r.p = p;
    return r;
  }
  std::array<double, 2> face_curvatures(Index, double, double) const override { return {}; }
  std::vector<Index> curves_of_face(Index) const override { return {}; }
  std::vector<Index> faces_of_volume(Index) const override {
    std::vector<Index> f(faces_);
    for (Index i = 0; i < faces_; ++i) f[i] = i;
    return f;
  }
  std::vector<Index> faces_of_curve(Index) const override { return {}; }
  std::array<Index, 2> vertices_of_curve(Index) const override { return {kNone, kNone}; }

 private:
  Index faces_;
};

// A surface Mesh from nodes and quads; quad_face from `face_of(quad)`.
template <class FaceOf>
Mesh surface_mesh(const Nodes& nodes, const std::vector<Quad>& quads, FaceOf face_of) {
  Mesh m;
  m.nodes = nodes;
  m.quads = quads;
  for (std::size_t q = 0; q < quads.size(); ++q) m.quad_face.push_back(face_of(q));
  return m;
}

inline std::string model_path(const std::string& name) {
  return std::string(GEODE_MODELS_DIR) + "/" + name;
}

// Loads (with imprint and merge for several volumes) and meshes the surfaces with size h.
inline Status load_and_mesh(const std::string& path, double h, CadModel& cad, Mesh& surface,
                            SurfaceMeshReport& rep, int threads = 2) {
  Status s = CadModel::load(path, cad);
  if (!s.ok()) return s;
  if (cad.num_volumes() > 1) {
    ImprintOptions io;
    io.overlap = OverlapPolicy::kKeep;
    ImprintReport ir;
    s = cad.imprint_merge(io, ir);
    if (!s.ok()) return s;
  }
  SurfaceMeshOptions opt;
  opt.size.size = h;
  Context ctx;
  ctx.threads = threads;
  return mesh_surfaces(cad, opt, surface, rep, ctx);
}

}  // namespace geode::test
