// CadModel::load: STEP (through XCAF, so assembly placements are applied and each solid gets its
// product name), IGES (free faces sewn into solids) and BREP, then ShapeFix healing and ids.
// TOOLCHAIN.md: the readers report success on broken files, so every stage is checked.
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeAnalysis_Shell.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "geometry/cad_model_impl.h"
#include "geometry/shape_utils.h"

namespace geode {

namespace {

std::string label_name(const TDF_Label& l) {
  Handle(TDataStd_Name) n;
  if (!l.FindAttribute(TDataStd_Name::GetID(), n)) return {};
  return TCollection_AsciiString(n->Get()).ToCString();
}

// Names OCCT's own writer gives to anonymous sub-products: a part's name is then its parent's.
bool generic_name(const std::string& n) {
  return n.empty() || n == "SOLID" || n == "COMPOUND" || n == "SHELL" || n == "COMPSOLID" ||
         n == "NONE";
}

// Walks the XCAF assembly tree, composing placements, and adds each placed part to `out`; its
// solids are named after the part's product (or the nearest ancestor's, if it has a generic one).
void walk_xcaf(const TDF_Label& l, const TopLoc_Location& loc, const std::string& parent,
               BRep_Builder& b, TopoDS_Compound& out, SolidNames& names) {
  std::string name = label_name(l);
  if (generic_name(name)) name = parent;
  if (XCAFDoc_ShapeTool::IsAssembly(l)) {
    TDF_LabelSequence comps;
    XCAFDoc_ShapeTool::GetComponents(l, comps);
    for (const TDF_Label& c : comps) {
      TDF_Label ref;
      if (!XCAFDoc_ShapeTool::GetReferredShape(c, ref)) continue;
      walk_xcaf(ref, loc * XCAFDoc_ShapeTool::GetLocation(c), name, b, out, names);
    }
    return;
  }
  TopoDS_Shape s = XCAFDoc_ShapeTool::GetShape(l);
  if (s.IsNull()) return;
  s = s.Moved(loc);
  if (!name.empty())
    for (TopExp_Explorer ex(s, TopAbs_SOLID); ex.More(); ex.Next()) names.Bind(ex.Current(), name);
  b.Add(out, s);
}

Status read_step(const std::string& path, TopoDS_Shape& shape, SolidNames& names) {
  STEPCAFControl_Reader reader;
  reader.SetColorMode(false);
  reader.SetLayerMode(false);
  reader.SetPropsMode(false);
  reader.SetGDTMode(false);
  reader.SetMatMode(false);
  reader.SetViewMode(false);
  reader.SetNameMode(true);
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    return Status::BadInput(path + ": not a readable STEP file");
  if (reader.ChangeReader().NbRootsForTransfer() == 0)
    return Status::BadInput(path + ": STEP file has no transferable entities");
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  const bool done = reader.Transfer(doc);
  if (!done) {
    app->Close(doc);
    return Status::BadInput(path + ": STEP transfer failed (no shape could be built)");
  }
  Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  TDF_LabelSequence free;
  tool->GetFreeShapes(free);
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  for (const TDF_Label& l : free) walk_xcaf(l, TopLoc_Location(), std::string(), b, c, names);
  app->Close(doc);
  shape = c;
  return Status::Ok();
}

Status read_iges(const std::string& path, TopoDS_Shape& shape) {
  IGESControl_Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    return Status::BadInput(path + ": not a readable IGES file");
  if (reader.TransferRoots() == 0 || reader.NbShapes() == 0)
    return Status::BadInput(path + ": IGES file has no transferable entities");
  shape = reader.OneShape();
  return Status::Ok();
}

Status read_brep(const std::string& path, TopoDS_Shape& shape) {
  BRep_Builder b;
  if (!BRepTools::Read(shape, path.c_str(), b) || shape.IsNull())
    return Status::BadInput(path + ": not a readable BREP file");
  return Status::Ok();
}

// Sews the free faces of `in` and makes a solid of every shell that closes. Tries the given
// tolerance, then a looser one (IGES exports are often sewn only at ~1e-4 of the diagonal).
Status solids_from_faces(const std::string& path, const TopoDS_Shape& in, double tol, double diag,
                         TopoDS_Compound& out, int& nsolids) {
  int nfaces = 0;
  for (TopExp_Explorer ex(in, TopAbs_FACE); ex.More(); ex.Next()) ++nfaces;
  if (nfaces == 0) return Status::BadInput(path + ": contains no solid and no faces");
  int open = 0;
  for (double t : {tol, std::max(tol, 1e-4 * diag)}) {
    BRepBuilderAPI_Sewing sew(t);
    for (TopExp_Explorer ex(in, TopAbs_FACE); ex.More(); ex.Next()) sew.Add(ex.Current());
    sew.Perform();
    const TopoDS_Shape sewn = sew.SewedShape();
    BRep_Builder b;
    b.MakeCompound(out);
    nsolids = 0;
    open = 0;
    for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next()) {
      const TopoDS_Shell& sh = TopoDS::Shell(ex.Current());
      if (!BRep_Tool::IsClosed(sh)) { ++open; continue; }
      TopoDS_Solid so = ShapeFix_Solid().SolidFromShell(sh);
      if (so.IsNull()) { ++open; continue; }
      b.Add(out, so);
      ++nsolids;
    }
    if (open == 0 && nsolids > 0) return Status::Ok();
  }
  if (nsolids == 0)
    return Status::BadInput(path + ": contains no solid: " + std::to_string(nfaces) +
                            " free face(s) that do not sew into a closed shell");
  return Status::BadInput(path + ": " + std::to_string(open) +
                          " open shell(s) remain after sewing; not a closed solid");
}

// Heals the solids (ShapeFix) and carries their names through the fix's history.
TopoDS_Shape heal(const TopoDS_Shape& solids, SolidNames& names) {
  ShapeFix_Shape fix(solids);
  fix.Perform();
  TopoDS_Shape healed = fix.Shape();
  SolidNames renamed;
  for (SolidNames::Iterator it(names); it.More(); it.Next()) {
    const TopoDS_Shape now = fix.Context()->Apply(it.Key());
    for (TopExp_Explorer ex(now, TopAbs_SOLID); ex.More(); ex.Next()) renamed.Bind(ex.Current(), it.Value());
  }
  names = renamed;
  return healed;
}

// The number of free (open) edges of a solid's shells.
int free_edges(const TopoDS_Shape& solid) {
  ShapeAnalysis_Shell sas;
  sas.LoadShells(solid);
  sas.CheckOrientedShells(solid, /*alsofree=*/true);
  if (!sas.HasFreeEdges()) return 0;
  int n = 0;
  for (TopExp_Explorer ex(sas.FreeEdges(), TopAbs_EDGE); ex.More(); ex.Next()) ++n;
  return n;
}

Status read_by_extension(const std::string& path, TopoDS_Shape& shape, SolidNames& names) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".step" || ext == ".stp") return read_step(path, shape, names);
  if (ext == ".iges" || ext == ".igs") return read_iges(path, shape);
  if (ext == ".brep" || ext == ".brp") return read_brep(path, shape);
  return Status::BadInput(path + ": unknown extension '" + ext +
                          "' (expected .step/.stp, .iges/.igs or .brep/.brp)");
}

Status check_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::BadInput(path + ": no such file");
  if (fs::is_directory(path, ec)) return Status::BadInput(path + ": is a directory, not a CAD file");
  if (fs::file_size(path, ec) == 0 || ec) return Status::BadInput(path + ": empty file");
  return Status::Ok();
}

// OCCT's readers also print straight to stdout (BRepTools: "File was not written with this version
// of the topology", the STEP parser's "ERR StepFile" lines), past the messenger: stdout must carry
// only our JSON, so it points at /dev/null while a reader runs. Loading is single-threaded.
class MuteStdout {
 public:
  MuteStdout() {
    std::fflush(stdout);
    std::cout.flush();
    saved_ = ::dup(1);
    int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 1);
    if (null >= 0) ::close(null);
  }
  ~MuteStdout() {
    std::fflush(stdout);
    std::cout.flush();
    if (saved_ >= 0) { ::dup2(saved_, 1); ::close(saved_); }
  }
  MuteStdout(const MuteStdout&) = delete;
  MuteStdout& operator=(const MuteStdout&) = delete;

 private:
  int saved_ = -1;
};

Status load_impl(const std::string& path, CadModel::Impl& m, const LoadOptions& opt) {
  if (Status s = check_file(path); !s.ok()) return s;
  TopoDS_Shape raw;
  {
    MuteStdout mute;
    if (Status s = read_by_extension(path, raw, m.names); !s.ok()) return s;
  }
  if (raw.IsNull()) return Status::BadInput(path + ": the reader gave an empty shape");
  BRep_Builder b;
  TopoDS_Compound solids;
  b.MakeCompound(solids);
  int nsolids = 0;
  for (TopExp_Explorer ex(raw, TopAbs_SOLID); ex.More(); ex.Next(), ++nsolids) b.Add(solids, ex.Current());
  if (nsolids == 0) {
    const double diag = box_diagonal(raw);
    const double tol = opt.sew_tolerance > 0 ? opt.sew_tolerance : 1e-6 * diag;
    if (Status s = solids_from_faces(path, raw, tol, diag, solids, nsolids); !s.ok()) return s;
  }
  m.shape = opt.heal ? heal(solids, m.names) : TopoDS_Shape(solids);
  TopTools_IndexedMapOfShape smap;
  TopExp::MapShapes(m.shape, TopAbs_SOLID, smap);
  if (smap.Extent() < nsolids)  // ShapeFix turns a solid whose shell stays open into a shell
    return Status::BadInput(path + ": " + std::to_string(nsolids - smap.Extent()) + " of " +
                            std::to_string(nsolids) +
                            " solid(s) have open shells that healing cannot close");
  for (int i = 1; i <= smap.Extent(); ++i)
    if (int n = free_edges(smap(i)); n > 0)
      return Status::BadInput(path + ": solid " + std::to_string(i - 1) + " has an open shell (" +
                              std::to_string(n) + " free edges)");
  m.path = path;
  index_model(m);
  return Status::Ok();
}

}  // namespace

Status CadModel::load(const std::string& path, CadModel& out, const LoadOptions& opt) {
  auto impl = std::make_unique<Impl>();
  try {
    Status s = load_impl(path, *impl, opt);
    if (!s.ok()) return s;
  } catch (const Standard_Failure& e) {
    return Status::BadInput(path + ": OCCT failed while reading: " + e.GetMessageString());
  } catch (const std::exception& e) {
    return Status::BadInput(path + ": failed while reading: " + e.what());
  }
  out.impl_ = std::move(impl);
  return Status::Ok();
}

}  // namespace geode
