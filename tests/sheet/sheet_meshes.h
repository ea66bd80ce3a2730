// Small meshes for the sheet tests: a twisted ring whose sheet self-intersects, and a grid whose
// boundary nodes are owned by the faces, curves and vertices of an analytic box.
#pragma once
#include <cmath>

#include "mesher/core/quality.h"
#include "tests/core/test_meshes.h"
#include "tests/curve/analytic_cad.h"

namespace geode::test {

// A ring of n hexes about the z axis (radius 3, square section of side 1) whose section turns by a
// quarter turn going once round: the edges of one direction come back as those of the other, so
// the two sheets through the section are one sheet crossing every hex twice.
inline Mesh twisted_ring(int n) {
  Mesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * pi * i / n, ph = 0.5 * pi * i / n;
    const Vec3 radial(std::cos(th), std::sin(th), 0), z(0, 0, 1);
    for (int k = 0; k < 4; ++k) {
      const double a = ph + pi / 4 + k * pi / 2;
      m.nodes.add(3.0 * radial + 0.7 * (std::cos(a) * radial + std::sin(a) * z));
    }
  }
  auto node = [&](int i, int k) {
    if (i == n) { i = 0; k += 1; }  // the quarter turn
    return static_cast<Index>(4 * i + (k % 4));
  };
  for (int i = 0; i < n; ++i) {
    Hex h{node(i, 0), node(i, 1), node(i, 2), node(i, 3),
          node(i + 1, 0), node(i + 1, 1), node(i + 1, 2), node(i + 1, 3)};
    m.hexes.push_back(h);
    if (hex_volume(m.hex_points(i)) < 0) {
      std::swap(m.hexes[i][1], m.hexes[i][3]);
      std::swap(m.hexes[i][5], m.hexes[i][7]);
    }
    m.hex_block.push_back(0);
  }
  return m;
}

// Gives the boundary nodes of a grid_mesh(nx, ny, nz) their owners on make_box(nx, ny, nz).
inline void own_by_box(Mesh& m, const AnalyticCad& cad, int nx, int ny, int nz) {
  const int n[3] = {nx, ny, nz};
  for (Index i = 0; i < m.nodes.size(); ++i) {
    const Vec3 p = m.nodes.point(i);
    int ext = 0, bits = 0, face = -1;
    for (int a = 0; a < 3; ++a) {
      const bool lo = std::abs(p[a]) < 1e-12, hi = std::abs(p[a] - n[a]) < 1e-12;
      if (lo || hi) { ++ext; face = 2 * a + (hi ? 1 : 0); }
      if (hi) bits |= 1 << a;
    }
    if (ext == 3) {
      m.nodes.set_owner(i, {OwnerDim::kVertex, bits, 0, 0});
    } else if (ext == 2) {
      for (Index c = 0; c < cad.num_curves(); ++c) {
        const CadQuery& q = cad;
        const Projection pr = q.project_to_curve(c, p);
        if (pr.ok && pr.distance < 1e-9) { m.nodes.set_owner(i, {OwnerDim::kCurve, c, pr.u, 0}); break; }
      }
    } else if (ext == 1) {
      const CadQuery& q = cad;
      const Projection pr = q.project_to_face(face, p);
      m.nodes.set_owner(i, {OwnerDim::kSurface, face, pr.u, pr.v});
    } else {
      m.nodes.set_owner(i, {OwnerDim::kVolume, 0, 0, 0});
    }
  }
  Block b;
  b.id = 1;
  b.volume = 0;
  m.blocks = {b};
}

}  // namespace geode::test
