// See vtu_tets.h. ASCII VTU (VTK XML UnstructuredGrid 0.1), small dumps only.
#include "io/vtu_tets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"

namespace geode {

Status write_tets_vtu(const std::string& path, const std::vector<double>& points,
                      const std::vector<Index>& tets, Index surface_points) {
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) return Status::BadInput(path + ": cannot open for writing");
    const std::size_t np = points.size() / 3, nt = tets.size() / 4;
    std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
                    "<UnstructuredGrid><Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", np, nt);
    std::fprintf(f, "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < np; ++i)
      std::fprintf(f, "%.17g %.17g %.17g\n", points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    std::fprintf(f, "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
    for (std::size_t t = 0; t < nt; ++t)
      std::fprintf(f, "%d %d %d %d\n", tets[4 * t], tets[4 * t + 1], tets[4 * t + 2], tets[4 * t + 3]);
    std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
    for (std::size_t t = 0; t < nt; ++t) std::fprintf(f, "%zu\n", 4 * (t + 1));
    std::fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (std::size_t t = 0; t < nt; ++t) std::fprintf(f, "10\n");
    std::fprintf(f, "</DataArray>\n</Cells>\n<CellData>\n<DataArray type=\"Int32\" Name=\"boundary\" format=\"ascii\">\n");
    for (std::size_t t = 0; t < nt; ++t) {
      int on = 0;
      for (int k = 0; k < 4; ++k) on += tets[4 * t + k] < surface_points;
      std::fprintf(f, "%d\n", on >= 3 ? 1 : 0);
    }
    std::fprintf(f, "</DataArray>\n<DataArray type=\"Float64\" Name=\"edge_ratio\" format=\"ascii\">\n");
    for (std::size_t t = 0; t < nt; ++t) {
      double lo = INFINITY, hi = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
          double l = 0;
          for (int c = 0; c < 3; ++c) {
            const double d = points[3 * tets[4 * t + a] + c] - points[3 * tets[4 * t + b] + c];
            l += d * d;
          }
          lo = std::min(lo, std::sqrt(l)); hi = std::max(hi, std::sqrt(l));
        }
      std::fprintf(f, "%.6g\n", hi > 0 ? lo / hi : 0.0);
    }
    std::fprintf(f, "</DataArray>\n</CellData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n");
    const bool ok = std::ferror(f) == 0;
    if (std::fclose(f) != 0 || !ok) return Status::Failed(path + ": write failed");
    return Status::Ok();
  });
}

}  // namespace geode
