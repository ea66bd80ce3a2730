// CadModel::tessellate_volume: BRepMesh on the volume's solid, read back per face with the face's
// orientation in that solid (TOOLCHAIN.md: apply the location, flip REVERSED faces).
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include "geometry/cad_model.h"
#include "geometry/cad_model_impl.h"

namespace geode {

Status CadModel::tessellate_volume(Index volume, double deflection, std::vector<Vec3>& points,
                                   std::vector<std::array<Index, 3>>& triangles,
                                   std::vector<Index>& face) const {
  points.clear();
  triangles.clear();
  face.clear();
  if (volume < 0 || volume >= impl_->smap.Extent() || !(deflection > 0))
    return Status::BadInput("tessellate: no volume " + std::to_string(volume));
  try {
    const TopoDS_Shape& solid = impl_->smap(volume + 1);
    BRepMesh_IncrementalMesh mesher(solid, deflection, false, 0.35, false);
    for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
      const TopoDS_Face& f = TopoDS::Face(ex.Current());
      const Index id = impl_->fmap.FindIndex(f) - 1;
      TopLoc_Location loc;
      const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
      if (tri.IsNull()) return Status::Failed("tessellate: face " + std::to_string(id) + " has no triangulation");
      const gp_Trsf t = loc.Transformation();
      const Index base = static_cast<Index>(points.size());
      for (int i = 1; i <= tri->NbNodes(); ++i) {
        const gp_Pnt p = tri->Node(i).Transformed(t);
        points.emplace_back(p.X(), p.Y(), p.Z());
      }
      const bool flip = f.Orientation() == TopAbs_REVERSED;
      for (int i = 1; i <= tri->NbTriangles(); ++i) {
        int a, b, c;
        tri->Triangle(i).Get(a, b, c);
        if (flip) std::swap(b, c);
        if (a == b || b == c || a == c) continue;
        triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
        face.push_back(id);
      }
    }
  } catch (const Standard_Failure& e) {
    return Status::Failed(std::string("tessellate: ") + e.GetMessageString());
  }
  return Status::Ok();
}

}  // namespace geode
