// The project's sample models, built with OCCT primitives, Booleans and sweeps, and written as
// AP214 STEP through XCAF (so each part carries a product name). The header time stamp is fixed
// (or taken from SOURCE_DATE_EPOCH), so the files are byte-identical across runs.
#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_StepModel.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <TopExp_Explorer.hxx>
#include <Standard_Failure.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopTools_ListOfShape.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <utility>

#include "geometry/sample_models.h"

namespace geode {

namespace {

struct Part {
  std::string name;
  TopoDS_Shape shape;      // at the part's own origin
  gp_Trsf placement;       // where the assembly puts it
};

// ISO 8601 time stamp for the STEP header: SOURCE_DATE_EPOCH when set (reproducible builds),
// else a fixed date, never the clock.
std::string header_time() {
  std::time_t t = 1767225600;  // 2026-01-01T00:00:00Z
  if (const char* e = std::getenv("SOURCE_DATE_EPOCH")) t = static_cast<std::time_t>(std::atoll(e));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// Writes the parts as one STEP file: a single part as a plain product, several as an assembly
// named after the file, each component placed by its location.
Status write_step(const std::string& path, const std::string& name, const std::vector<Part>& parts) {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  if (parts.size() == 1) {
    TDF_Label l = tool->AddShape(parts[0].shape.Moved(TopLoc_Location(parts[0].placement)), false);
    TDataStd_Name::Set(l, parts[0].name.c_str());
  } else {
    TDF_Label asm_label = tool->NewShape();
    TDataStd_Name::Set(asm_label, name.c_str());
    for (const Part& p : parts) {
      TDF_Label l = tool->AddShape(p.shape, false);
      TDataStd_Name::Set(l, p.name.c_str());
      tool->AddComponent(asm_label, l, TopLoc_Location(p.placement));
    }
    tool->UpdateAssemblies();
  }
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", "MM");
  STEPCAFControl_Writer writer;
  writer.SetNameMode(true);
  const bool ok = writer.Transfer(doc, STEPControl_AsIs);
  if (ok) {
    // The writer numbers assembly links from a process-wide counter: renumber them per file.
    Handle(StepData_StepModel) model = writer.ChangeWriter().Model();
    int k = 0;
    for (int i = 1; i <= model->NbEntities(); ++i) {
      Handle(StepRepr_NextAssemblyUsageOccurrence) nauo =
          Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(model->Value(i));
      if (!nauo.IsNull()) nauo->SetId(new TCollection_HAsciiString(++k));
    }
    APIHeaderSection_MakeHeader header(model);
    header.SetName(new TCollection_HAsciiString(name.c_str()));
    header.SetTimeStamp(new TCollection_HAsciiString(header_time().c_str()));
    header.SetAuthorValue(1, new TCollection_HAsciiString("geode"));
    header.SetOrganizationValue(1, new TCollection_HAsciiString("geode project"));
    header.SetOriginatingSystem(new TCollection_HAsciiString("geode sample_models"));
  }
  const bool written = ok && writer.Write(path.c_str()) == IFSelect_RetDone;
  app->Close(doc);
  if (!written) return Status::Internal(path + ": could not write STEP file");
  return Status::Ok();
}

gp_Trsf translation(double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return t;
}

// 100 x 60 x 40 box with a vertical through-hole of radius 12 at its centre.
TopoDS_Shape box_hole() {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(100, 60, 40).Shape();
  TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(50, 30, -1), gp::DZ()), 12, 42).Shape();
  return BRepAlgoAPI_Cut(box, hole).Shape();
}

// L-shaped profile (base 80 x 10, upright 10 x 60) in the XZ plane extruded 40 along Y, with a
// vertical hole of radius 6 through the base.
TopoDS_Shape l_bracket() {
  BRepBuilderAPI_MakePolygon poly;
  for (auto [x, z] : {std::pair{0.0, 0.0}, {80.0, 0.0}, {80.0, 10.0}, {10.0, 10.0}, {10.0, 60.0},
                      {0.0, 60.0}})
    poly.Add(gp_Pnt(x, 0, z));
  poly.Close();
  TopoDS_Face profile = BRepBuilderAPI_MakeFace(poly.Wire(), true).Face();
  TopoDS_Shape solid = BRepPrimAPI_MakePrism(profile, gp_Vec(0, 40, 0)).Shape();
  TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(50, 20, -1), gp::DZ()), 6, 12).Shape();
  return BRepAlgoAPI_Cut(solid, hole).Shape();
}

// A 100 mm cube whose six faces are split by a centred circle of radius 25 (the Geode paper's
// "cube with imprinted circles"): the circles become edges, the solid stays one volume.
TopoDS_Shape cube_circles() {
  TopoDS_Shape cube = BRepPrimAPI_MakeBox(100, 100, 100).Shape();
  TopTools_ListOfShape args, tools;
  args.Append(cube);
  const gp_Pnt c(50, 50, 50);
  for (const gp_Dir& d : {gp::DX(), gp::DY(), gp::DZ()})
    for (double side : {-1.0, 1.0}) {
      const gp_Pnt centre = c.Translated(gp_Vec(d) * (50 * side));
      tools.Append(BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(centre, d), 25)).Edge());
    }
  BRepAlgoAPI_Splitter split;
  split.SetArguments(args);
  split.SetTools(tools);
  split.Build();
  return split.IsDone() ? split.Shape() : TopoDS_Shape();
}

// A 20 x 20 square section swept along a path with two 90-degree bends of radius 40: a straight
// run of 100 along X, a bend to +Y, 100 along Y, a bend back to +X and 100 along X.
TopoDS_Shape square_duct() {
  const double r = 40, l = 100;
  const gp_Pnt p0(0, 0, 0), p1(l, 0, 0), p2(l + r, r, 0), p3(l + r, r + l, 0), p4(l + 2 * r, 2 * r + l, 0),
      p5(2 * l + 2 * r, 2 * r + l, 0);
  const double s = std::sqrt(0.5);
  BRepBuilderAPI_MakeWire path;
  path.Add(BRepBuilderAPI_MakeEdge(p0, p1).Edge());
  path.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(p1, gp_Pnt(l + r * s, r - r * s, 0), p2).Value()).Edge());
  path.Add(BRepBuilderAPI_MakeEdge(p2, p3).Edge());
  path.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(p3, gp_Pnt(l + r + r - r * s, r + l + r * s, 0), p4).Value()).Edge());
  path.Add(BRepBuilderAPI_MakeEdge(p4, p5).Edge());
  BRepBuilderAPI_MakePolygon sq;
  for (auto [y, z] : {std::pair{-10.0, -10.0}, {10.0, -10.0}, {10.0, 10.0}, {-10.0, 10.0}})
    sq.Add(gp_Pnt(0, y, z));
  sq.Close();
  TopoDS_Face profile = BRepBuilderAPI_MakeFace(sq.Wire(), true).Face();
  BRepOffsetAPI_MakePipe pipe(path.Wire(), profile);
  pipe.Build();
  return pipe.IsDone() ? pipe.Shape() : TopoDS_Shape();
}

// A Boolean's result is a compound holding one solid: write the solid itself, so the product
// is the part and not an anonymous "COMPOUND" inside it.
// A hollow stepped shaft revolved about z (issue 6's rotational sweep): bore r = 8, a collar
// r = 30 (z 0..10), a cone to r = 18 at z = 40, r = 18 to z = 55, a ring r = 24 to z = 70.
TopoDS_Shape ring_shaft() {
  BRepBuilderAPI_MakePolygon p;
  for (const auto& [r, z] : std::vector<std::pair<double, double>>{
           {8, 0}, {30, 0}, {30, 10}, {18, 40}, {18, 55}, {24, 55}, {24, 70}, {8, 70}})
    p.Add(gp_Pnt(r, 0, z));
  p.Close();
  const TopoDS_Face section = BRepBuilderAPI_MakeFace(p.Wire(), true).Face();
  return BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))).Shape();
}

// A cylinder r = 30, h = 40 with a cone-shaped cavity from below (r 25 at the bottom to r 5 at
// its ceiling, z = 36, 4 under the top): a multisweep whose ceiling is a source just under the
// target top, reached through the cavity's slanted wall (36 high, 41.2 long) against the outer
// wall's 40, as exhaust_manifold.brep's transition (multisweep_constraints.h, order rows).
TopoDS_Shape ceiling_block() {
  TopoDS_Shape body = BRepPrimAPI_MakeCylinder(30, 40).Shape();
  TopoDS_Shape cavity =
      BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, -1), gp::DZ()), 25.54, 5, 37).Shape();
  return BRepAlgoAPI_Cut(body, cavity).Shape();
}

// A cylinder r = 20, h = 15 with a boss r = 7, h = 12 on its top, off the axis (at x = 6, y = -4),
// fused into one solid: swept from the bottom, the top annulus is a target with the boss's foot
// circle inside the swept section (no side column arrives there), which must be imprinted on the
// bottom (target_imprint.h).
TopoDS_Shape boss_block() {
  TopoDS_Shape base = BRepPrimAPI_MakeCylinder(20, 15).Shape();
  TopoDS_Shape boss = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(6, -4, 15), gp::DZ()), 7, 12).Shape();
  return BRepAlgoAPI_Fuse(base, boss).Shape();
}

TopoDS_Shape single_solid(const TopoDS_Shape& s) {
  TopoDS_Shape solid;
  int n = 0;
  for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next(), ++n) solid = ex.Current();
  return n == 1 ? solid : s;
}

std::vector<std::pair<std::string, std::vector<Part>>> all_models() {
  std::vector<std::pair<std::string, std::vector<Part>>> m;
  m.push_back({"box_hole", {{"box_hole", box_hole(), {}}}});
  m.push_back({"cylinder", {{"cylinder", BRepPrimAPI_MakeCylinder(20, 60).Shape(), {}}}});
  m.push_back({"l_bracket", {{"l_bracket", l_bracket(), {}}}});
  m.push_back({"cube_circles", {{"cube_circles", cube_circles(), {}}}});
  m.push_back({"square_duct", {{"square_duct", square_duct(), {}}}});
  // Truncated cone: base radius 30, top radius 10, height 50.
  m.push_back({"cone", {{"cone", BRepPrimAPI_MakeCone(30, 10, 50).Shape(), {}}}});
  m.push_back({"ring_shaft", {{"ring_shaft", ring_shaft(), {}}}});
  // Base plate 140 x 100 x 10, a 40 x 40 x 30 block on it at (30, 30) and a boss r = 10, h = 50
  // on it beside the block (axis at x = 105, y = 50): each part is modelled at its own origin and
  // placed by the assembly. Routed by `geode mesh` (issue 6): the block maps, the boss sweeps and
  // the base (its top imprinted by both) is Geode: three schemes in one conformal mesh.
  m.push_back({"assembly3",
               {{"base", BRepPrimAPI_MakeBox(140, 100, 10).Shape(), {}},
                {"block", BRepPrimAPI_MakeBox(40, 40, 30).Shape(), translation(30, 30, 10)},
                {"boss", BRepPrimAPI_MakeCylinder(10, 50).Shape(), translation(105, 50, 10)}}});
  // Three touching cylinders r = 20, h = 20 stacked along z (lower, middle, upper): the middle one
  // shares both disks, so sweeping it re-meshes a shared face, and the upper one is swept from the
  // middle one's swept quads (mesh_assembly.h, dependency order).
  m.push_back({"cylinder_stack",
               {{"lower", BRepPrimAPI_MakeCylinder(20, 20).Shape(), {}},
                {"middle", BRepPrimAPI_MakeCylinder(20, 20).Shape(), translation(0, 0, 20)},
                {"upper", BRepPrimAPI_MakeCylinder(20, 20).Shape(), translation(0, 0, 40)}}});
  m.push_back({"ceiling_block", {{"ceiling_block", ceiling_block(), {}}}});
  m.push_back({"boss_block", {{"boss_block", boss_block(), {}}}});
  // boss_block standing on a plate 50 x 50 x 5 that shares its bottom disk: the boss's foot circle
  // projects onto that shared source, whose mesh stays, so it is not imprinted (target_imprint.h)
  // and the multisweep falls back to proximity pinning, as as1_assembly's plate does.
  m.push_back({"boss_plate",
               {{"plate", BRepPrimAPI_MakeBox(50, 50, 5).Shape(), translation(-25, -25, -5)},
                {"boss_block", boss_block(), {}}}});
  return m;
}

}  // namespace

Status write_sample_models(const std::string& dir, std::vector<std::string>* written) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::BadInput(dir + ": cannot create folder: " + ec.message());
  try {
    for (auto& [name, parts] : all_models()) {
      for (Part& p : parts) {
        if (p.shape.IsNull()) return Status::Internal(name + ": building the shape failed");
        p.shape = single_solid(p.shape);
      }
      const std::string path = dir + "/" + name + ".step";
      if (Status s = write_step(path, name, parts); !s.ok()) return s;
      if (written) written->push_back(path);
    }
  } catch (const Standard_Failure& e) {
    return Status::Internal(std::string("sample models: OCCT failed: ") + e.GetMessageString());
  }
  return Status::Ok();
}

}  // namespace geode
