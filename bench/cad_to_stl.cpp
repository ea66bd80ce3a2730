// cad_to_stl CAD OUT.stl [VOLUME] [DEFLECTION_REL]: one volume of a CAD file tessellated by OCCT
// (CadModel::tessellate_volume, BRepMesh) and written as an ASCII STL (io/stl_reader.h write_stl),
// the closed triangle surface `geode grid` meshes without a CAD. Deflection relative to the bbox
// diagonal (default 1e-3).
#include <cstdio>
#include <cstdlib>

#include "geometry/cad_model.h"
#include "io/stl_reader.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s CAD OUT.stl [VOLUME] [DEFLECTION_REL]\n", argv[0]);
    return 1;
  }
  geode::CadModel cad;
  geode::Status s = geode::CadModel::load(argv[1], cad);
  if (!s.ok()) { std::fprintf(stderr, "%s\n", s.message.c_str()); return 2; }
  const geode::Index volume = argc > 3 ? std::atoi(argv[3]) : 0;
  const double rel = argc > 4 ? std::atof(argv[4]) : 1e-3;
  if (volume < 0 || volume >= cad.num_volumes()) { std::fprintf(stderr, "no volume %d\n", volume); return 2; }
  std::vector<geode::Vec3> points;
  std::vector<std::array<geode::Index, 3>> tris;
  std::vector<geode::Index> face;
  s = cad.tessellate_volume(volume, rel * cad.bbox().diagonal(), points, tris, face);
  if (s.ok()) s = geode::write_stl(argv[2], points, tris);
  if (!s.ok()) { std::fprintf(stderr, "%s\n", s.message.c_str()); return 2; }
  std::printf("%s: %zu triangles\n", argv[2], tris.size());
  return 0;
}
