#include "io/stl_reader.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace geode {
namespace {

struct Merger {
  std::map<std::tuple<double, double, double>, Index> ids;
  std::vector<Vec3>& points;
  Index id(const Vec3& p) {
    const auto key = std::make_tuple(p.x(), p.y(), p.z());
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    points.push_back(p);
    return ids[key] = static_cast<Index>(points.size()) - 1;
  }
};

void add_facet(Merger& m, const Vec3 (&v)[3], std::vector<std::array<Index, 3>>& tris) {
  const std::array<Index, 3> t{m.id(v[0]), m.id(v[1]), m.id(v[2])};
  if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) tris.push_back(t);
}

bool read_binary(const std::string& bytes, Merger& m, std::vector<std::array<Index, 3>>& tris) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50 * static_cast<std::size_t>(n)) return false;
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* at = bytes.data() + 84 + 50 * static_cast<std::size_t>(f) + 12;
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      float c[3];
      std::memcpy(c, at + 12 * k, 12);
      v[k] = Vec3(c[0], c[1], c[2]);
    }
    add_facet(m, v, tris);
  }
  return true;
}

bool read_ascii(const std::string& bytes, Merger& m, std::vector<std::array<Index, 3>>& tris) {
  std::istringstream in(bytes);
  std::string word;
  Vec3 v[3];
  int k = 0;
  while (in >> word) {
    if (word == "vertex") {
      if (k >= 3 || !(in >> v[k].x() >> v[k].y() >> v[k].z())) return false;
      ++k;
    } else if (word == "endloop") {
      if (k != 3) return false;
      add_facet(m, v, tris);
      k = 0;
    }
  }
  return k == 0;
}

}  // namespace

Status read_stl(const std::string& path, std::vector<Vec3>& points,
                std::vector<std::array<Index, 3>>& triangles) {
  points.clear();
  triangles.clear();
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::BadInput(path + ": cannot open");
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string bytes = ss.str();
  Merger m{{}, points};
  const bool ascii = bytes.compare(0, 5, "solid") == 0 && bytes.find("facet") != std::string::npos;
  const bool ok = ascii ? read_ascii(bytes, m, triangles) : read_binary(bytes, m, triangles);
  if (!ok) return Status::BadInput(path + ": not a valid " + (ascii ? "ASCII" : "binary") + " STL file");
  if (triangles.empty()) return Status::BadInput(path + ": no triangles");
  return Status::Ok();
}

Status write_stl(const std::string& path, const std::vector<Vec3>& points,
                 const std::vector<std::array<Index, 3>>& triangles, const std::string& name) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) return Status::BadInput(path + ": cannot write");
  std::fprintf(f, "solid %s\n", name.c_str());
  for (const auto& t : triangles) {
    const Vec3 n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).normalized();
    std::fprintf(f, " facet normal %.17g %.17g %.17g\n  outer loop\n", n.x(), n.y(), n.z());
    for (Index v : t)
      std::fprintf(f, "   vertex %.17g %.17g %.17g\n", points[v].x(), points[v].y(), points[v].z());
    std::fprintf(f, "  endloop\n endfacet\n");
  }
  std::fprintf(f, "endsolid %s\n", name.c_str());
  const bool ok = std::fclose(f) == 0;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return Status::BadInput(path + ": cannot write");
  }
  return Status::Ok();
}

}  // namespace geode
