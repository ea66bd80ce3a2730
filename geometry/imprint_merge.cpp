// CadModel::imprint_merge: OCCT's general fuse (BRepAlgoAPI_BuilderAlgo, the Boolean Component's
// "General Fuse" operator) of all solids, so touching solids share faces, then new ids. The split
// solids of the result are traced back to the input solids through the fuse's history: a split
// solid that is an image of two inputs is their common part, i.e. an overlap.
#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRep_Builder.hxx>
#include <Message_Report.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Compound.hxx>

#include <algorithm>
#include <cstdio>
#include <map>

#include "geometry/cad_model_impl.h"
#include "geometry/shape_utils.h"

namespace geode {

namespace {

using Owners = NCollection_DataMap<TopoDS_Shape, std::vector<int>, TopTools_ShapeMapHasher>;

struct FuseResult {
  std::vector<TopoDS_Shape> pieces;        // split solids, in input order
  std::vector<std::vector<int>> owners;    // input ids each piece is an image of, ascending
};

// General fuse of `inputs` (solids or compounds of solids; owner = position in the vector).
Status general_fuse(const std::string& path, const std::vector<TopoDS_Shape>& inputs,
                    const ImprintOptions& opt, FuseResult& out) {
  TopTools_ListOfShape args;
  std::vector<std::pair<TopoDS_Shape, int>> solids;
  for (int i = 0; i < static_cast<int>(inputs.size()); ++i)
    for (TopExp_Explorer ex(inputs[i], TopAbs_SOLID); ex.More(); ex.Next()) {
      args.Append(ex.Current());
      solids.emplace_back(ex.Current(), i);
    }
  BRepAlgoAPI_BuilderAlgo bop;
  bop.SetArguments(args);
  bop.SetRunParallel(opt.parallel);
  bop.SetNonDestructive(true);  // keep the loaded shapes intact (ids stay valid on failure)
  if (opt.fuzzy > 0) bop.SetFuzzyValue(opt.fuzzy);
  bop.Build();
  if (bop.HasErrors() || !bop.IsDone())
    return Status::Failed(path + ": general fuse (imprint and merge) of " +
                          std::to_string(solids.size()) + " solids failed");
  Owners owners;
  for (const auto& [s, owner] : solids) {
    TopTools_ListOfShape images = bop.Modified(s);
    if (images.IsEmpty() && !bop.IsDeleted(s)) images.Append(s);
    for (const TopoDS_Shape& im : images) {
      if (im.ShapeType() != TopAbs_SOLID) continue;
      std::vector<int>* o = owners.ChangeSeek(im);
      if (!o) {
        out.pieces.push_back(im);
        o = owners.Bound(im, {});
      }
      if (std::find(o->begin(), o->end(), owner) == o->end()) o->push_back(owner);
    }
  }
  for (const TopoDS_Shape& p : out.pieces) {
    std::vector<int> o = owners.Find(p);
    std::sort(o.begin(), o.end());
    out.owners.push_back(o);
  }
  return Status::Ok();
}

// Pairs of inputs sharing a piece, with the piece volumes summed; only those above the
// tolerance (relative to the smaller of the two inputs) count.
std::vector<Overlap> find_overlaps(const FuseResult& fr, const std::vector<double>& vol,
                                   const std::vector<std::string>& names, double rel_tol) {
  std::map<std::pair<int, int>, double> common;
  for (std::size_t k = 0; k < fr.pieces.size(); ++k) {
    const auto& o = fr.owners[k];
    if (o.size() < 2) continue;
    const double v = shape_volume(fr.pieces[k]);
    for (std::size_t i = 0; i < o.size(); ++i)
      for (std::size_t j = i + 1; j < o.size(); ++j) common[{o[i], o[j]}] += v;
  }
  std::vector<Overlap> r;
  for (const auto& [ab, v] : common) {
    const double smaller = std::min(std::abs(vol[ab.first]), std::abs(vol[ab.second]));
    if (v <= rel_tol * smaller) continue;
    r.push_back({ab.first, ab.second, names[ab.first], names[ab.second], v});
  }
  return r;
}

std::string overlap_message(const std::string& path, const std::vector<Overlap>& ov) {
  std::string m = path + ": ";
  for (std::size_t i = 0; i < ov.size(); ++i) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%svolumes %d (%s) and %d (%s) overlap by %.4g mm^3",
                  i ? "; " : "", ov[i].a, ov[i].name_a.c_str(), ov[i].b, ov[i].name_b.c_str(),
                  ov[i].common_volume);
    m += buf;
  }
  return m + "; use --overlap subtract|keep";
}

// The merged model: every piece is a volume; a common part is named after all its owners.
void adopt(CadModel::Impl& m, const FuseResult& fr, const std::vector<std::string>& names) {
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  SolidNames nn;
  for (std::size_t k = 0; k < fr.pieces.size(); ++k) {
    b.Add(c, fr.pieces[k]);
    std::string name;
    for (int o : fr.owners[k]) name += (name.empty() ? "" : "&") + names[o];
    nn.Bind(fr.pieces[k], name);
  }
  m.shape = c;
  m.names = nn;
  index_model(m);
}

Status imprint_impl(CadModel::Impl& m, const ImprintOptions& opt, ImprintReport& report) {
  const int n = m.smap.Extent();
  report = ImprintReport{};
  report.volumes_before = n;
  std::vector<TopoDS_Shape> inputs;
  std::vector<std::string> names;
  std::vector<double> vol;
  for (int i = 0; i < n; ++i) {
    inputs.push_back(m.smap(i + 1));
    names.push_back(m.volumes[i].name);
    vol.push_back(m.volumes[i].volume);
  }
  Status st = Status::Ok();
  if (n >= 2) {
    FuseResult fr;
    if (Status s = general_fuse(m.path, inputs, opt, fr); !s.ok()) return s;
    report.overlaps = find_overlaps(fr, vol, names, opt.overlap_tolerance);
    if (!report.overlaps.empty() && opt.overlap == OverlapPolicy::kSubtract) {
      // Remove each common part from the later volume, then fuse again: the parts now only touch.
      for (const Overlap& o : report.overlaps) {
        BRepAlgoAPI_Cut cut(inputs[o.b], inputs[o.a]);
        if (!cut.IsDone() || cut.HasErrors())
          return Status::Failed(m.path + ": subtracting volume " + std::to_string(o.a) +
                                " from volume " + std::to_string(o.b) + " failed");
        inputs[o.b] = cut.Shape();
      }
      fr = FuseResult{};
      if (Status s = general_fuse(m.path, inputs, opt, fr); !s.ok()) return s;
    } else if (!report.overlaps.empty() && opt.overlap == OverlapPolicy::kError) {
      st = Status::BadInput(overlap_message(m.path, report.overlaps));
    }
    adopt(m, fr, names);
  }
  for (const CadFace& f : m.faces)
    if (f.volumes.size() == 2) ++report.shared_faces;
  return st;
}

}  // namespace

Status CadModel::imprint_merge(const ImprintOptions& opt, ImprintReport& report) {
  try {
    return imprint_impl(*impl_, opt, report);
  } catch (const Standard_Failure& e) {
    return Status::Failed(impl_->path + ": OCCT failed in imprint and merge: " + e.GetMessageString());
  }
}

}  // namespace geode
