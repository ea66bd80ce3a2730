// The mesh data model: nodes as arrays with their CAD owner, hexes and quads as index tuples.
// Derived topology lives in topology.h (flat CSR arrays, rebuilt on demand, never patched).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mesher/core/index.h"

namespace geode {

using Vec3 = Eigen::Vector3d;

// Dimension of the CAD entity that owns a node (DESIGN.md: "a node's owner is (dim, id, params)").
enum class OwnerDim : std::int8_t { kVertex = 0, kCurve = 1, kSurface = 2, kVolume = 3, kNone = -1 };

struct Owner {
  OwnerDim dim = OwnerDim::kNone;
  Index id = kNone;  // CadModel id of the vertex, curve, face or volume
  double u = 0.0;    // t on a curve, u on a face
  double v = 0.0;    // v on a face
};

// Structure of arrays; every array has size() entries. Invariant (checked by validate.h and
// `geode quality --cad`): a node owned by a curve or face lies on it at its parameters.
struct Nodes {
  std::vector<double> x, y, z;
  std::vector<OwnerDim> owner_dim;
  std::vector<Index> owner_id;
  std::vector<double> u, v;

  Index size() const { return static_cast<Index>(x.size()); }
  Vec3 point(Index i) const { return {x[i], y[i], z[i]}; }
  void set_point(Index i, const Vec3& p) { x[i] = p.x(); y[i] = p.y(); z[i] = p.z(); }
  Owner owner(Index i) const { return {owner_dim[i], owner_id[i], u[i], v[i]}; }
  void set_owner(Index i, const Owner& o) {
    owner_dim[i] = o.dim; owner_id[i] = o.id; u[i] = o.u; v[i] = o.v;
  }
  Index add(const Vec3& p, const Owner& o = {});
  void reserve(std::size_t n);
  void resize(std::size_t n);
};

using Hex = std::array<Index, 8>;   // VTK corner order, see hex_table.h
using Quad = std::array<Index, 4>;  // counter-clockwise about the outward normal

// An element block: one per CAD volume in a meshed model (one Exodus block, one MSH physical volume).
struct Block {
  Index id = 0;             // 1-based in files
  std::string name;         // STEP product name where known
  Index volume = kNone;     // CadModel volume id
  std::string scheme;       // "map", "sweep", "geode", "read" ...
};

// A side set: hex faces, side in 0..5 per hex_table.h (Exodus side = side+1).
struct SideSet {
  Index id = 0;
  std::string name;
  Index cad_face = kNone;   // CadModel face id where the set is a CAD face
  std::vector<Index> hex;
  std::vector<std::int8_t> side;
};

struct NodeSet {
  Index id = 0;
  std::string name;
  std::vector<Index> nodes;
};

// A mesh: hexes (a volume mesh) and/or quads (a surface mesh, or the boundary of a volume mesh).
struct Mesh {
  Nodes nodes;
  std::vector<Hex> hexes;
  std::vector<Index> hex_block;   // index into blocks, one per hex
  std::vector<Block> blocks;
  std::vector<Quad> quads;
  std::vector<Index> quad_face;   // CadModel face id per quad, kNone if unknown
  std::vector<SideSet> side_sets;
  std::vector<NodeSet> node_sets;

  Index num_hexes() const { return static_cast<Index>(hexes.size()); }
  Index num_quads() const { return static_cast<Index>(quads.size()); }
  std::array<Vec3, 8> hex_points(Index h) const;
  std::array<Vec3, 4> quad_points(Index q) const;
};

}  // namespace geode
