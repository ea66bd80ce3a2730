#include "mesher/volume/route/classify_volume.h"
#include "mesher/volume/route/face_shared.h"
#include "mesher/volume/route/revolve_route.h"

#include <algorithm>
#include <map>
#include <set>

namespace geode {

const char* to_string(VolumeScheme s) {
  switch (s) {
    case VolumeScheme::kMap: return "map";
    case VolumeScheme::kSweep: return "sweep";
    case VolumeScheme::kGeode: return "geode";
  }
  return "?";
}

namespace {

std::set<Index> curves_of_uses(const route::FaceCorners& fc) {
  std::set<Index> out;
  for (const FaceLoop& l : fc.loops)
    for (const FaceLoop::Use& u : l.uses) out.insert(u.curve);
  return out;
}

std::vector<Index> side_curves(const route::FaceCorners& fc, int s) {
  std::vector<Index> out;
  for (Index i : fc.side_uses(s)) out.push_back(fc.loops[0].uses[i].curve);
  return out;
}

using route::face_shared;

}  // namespace

namespace {

// Propagates "cross" from the curves in `cross` through the side faces: in each side face the
// logical side holding a cross curve and its opposite are cross, the two others along.
bool propagate(const std::map<Index, const route::FaceCorners*>& side, std::set<Index>& cross,
               std::set<Index>& along, std::string& why) {
  for (const auto& [f, fc] : side)
    if (!fc->four_sided()) { why = "face " + std::to_string(f) + " is not four-sided"; return false; }
  std::set<Index> done;
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& [f, fc] : side) {
      if (done.count(f)) continue;
      int s0 = -1;
      for (int s = 0; s < 4 && s0 < 0; ++s)
        for (Index c : side_curves(*fc, s))
          if (cross.count(c)) { s0 = s; break; }
      if (s0 < 0) continue;
      for (int s = 0; s < 4; ++s) {
        const bool is_cross = (s - s0) % 2 == 0;
        for (Index c : side_curves(*fc, s)) {
          if (is_cross ? along.count(c) : cross.count(c)) {
            why = "curve " + std::to_string(c) + " runs both across and along (face " +
                  std::to_string(f) + ")";
            return false;
          }
          (is_cross ? cross : along).insert(c);
        }
      }
      done.insert(f);
      changed = true;
    }
  }
  if (done.size() != side.size()) {
    why = std::to_string(side.size() - done.size()) + " side faces not reached from the source";
    return false;
  }
  return true;
}

void fill(const std::map<Index, const route::FaceCorners*>& side, const std::set<Index>& cross,
          const std::set<Index>& along, VolumeRoute& r) {
  r.side_faces.clear();
  for (const auto& [f, fc] : side) r.side_faces.push_back(f);
  r.cross_curves.assign(cross.begin(), cross.end());
  r.along_curves.assign(along.begin(), along.end());
}

// Caps grown by the faces shared with another volume all of whose curves bound caps: a part's
// footprint imprinted into a cap (a block's on a plate's top) is part of that cap, not a side.
// Unshared faces are not taken: on a single part (an L bracket) that turned volumes Geode meshes
// into multisweeps whose interval constraints the surface mesher then failed to meet.
std::vector<Index> grow_caps(const CadQuery& cad, Index volume, std::vector<Index> caps,
                             const std::vector<route::FaceCorners>& corners) {
  bool changed = true;
  while (changed) {
    changed = false;
    std::set<Index> cap_curves;
    for (const route::FaceCorners& fc : corners)
      if (std::find(caps.begin(), caps.end(), fc.face) != caps.end()) {
        const std::set<Index> c = curves_of_uses(fc);
        cap_curves.insert(c.begin(), c.end());
      }
    for (const route::FaceCorners& fc : corners) {
      if (std::find(caps.begin(), caps.end(), fc.face) != caps.end() ||
          !face_shared(cad, volume, fc.face))
        continue;
      const std::set<Index> c = curves_of_uses(fc);
      if (std::all_of(c.begin(), c.end(), [&](Index k) { return cap_curves.count(k) > 0; })) {
        caps.push_back(fc.face);
        changed = true;
      }
    }
  }
  std::sort(caps.begin(), caps.end());
  return caps;
}

// The multisweep test on `caps`, then (when `grow` is set and growing adds a face) on the caps
// grown as above, alone and with each other face added as one more cap (the flat end opposite a
// split top). The shared caps go first and into keep_caps (they must be sources); all caps shared:
// target_shared. False with `why` when nothing sweeps.
bool try_multisweep(const CadQuery& cad, Index volume, const std::vector<Index>& caps, bool grow,
                    const std::vector<route::FaceCorners>& corners, VolumeRoute& out,
                    std::string& why) {
  std::vector<std::vector<Index>> sets;
  if (caps.size() > 2) sets.push_back(caps);
  const std::vector<Index> g = grow && !caps.empty() ? grow_caps(cad, volume, caps, corners) : caps;
  if (g != caps) {  // only a cap grown by a footprint is tried with one more cap
    if (g.size() > 2) sets.push_back(g);
    for (const route::FaceCorners& fc : corners)
      if (std::find(g.begin(), g.end(), fc.face) == g.end()) {
        std::vector<Index> h = g;
        h.push_back(fc.face);
        sets.push_back(h);
      }
  }
  for (std::vector<Index> set : sets) {
    std::stable_partition(set.begin(), set.end(), [&](Index c) { return face_shared(cad, volume, c); });
    VolumeRoute t;
    if (!multisweepable(set, corners, t)) {
      if (why.empty()) why = "multisweep over " + std::to_string(set.size()) + " caps: " + t.reason;
      continue;
    }
    for (Index c : set)
      if (face_shared(cad, volume, c)) t.keep_caps.push_back(c);
    t.target_shared = t.keep_caps.size() == set.size();
    out = t;
    return true;
  }
  return false;
}

}  // namespace

bool sweepable(const CadQuery& cad, Index volume, Index source, Index target,
               const std::vector<route::FaceCorners>& corners, VolumeRoute& r) {
  (void)cad;
  (void)volume;
  std::map<Index, const route::FaceCorners*> side;
  const route::FaceCorners *S = nullptr, *T = nullptr;
  for (const route::FaceCorners& fc : corners) {
    if (fc.face == source) S = &fc;
    else if (fc.face == target) T = &fc;
    else side[fc.face] = &fc;
  }
  if (!S || !T) { r.reason = "source or target not a face of the volume"; return false; }
  std::set<Index> cross = curves_of_uses(*S), along;
  const std::set<Index> tcurves = curves_of_uses(*T);
  for (Index c : tcurves)
    if (cross.count(c)) { r.reason = "source and target share a curve"; return false; }
  if (!propagate(side, cross, along, r.reason)) return false;
  for (Index c : tcurves)
    if (!cross.count(c)) { r.reason = "target curve " + std::to_string(c) + " is not a section"; return false; }
  r.source = source;
  r.target = target;
  fill(side, cross, along, r);
  return true;
}

bool multisweepable(const std::vector<Index>& caps, const std::vector<route::FaceCorners>& corners,
                    VolumeRoute& r) {
  std::map<Index, const route::FaceCorners*> side;
  std::set<Index> cross, along;
  for (const route::FaceCorners& fc : corners) {
    if (std::find(caps.begin(), caps.end(), fc.face) == caps.end()) { side[fc.face] = &fc; continue; }
    const std::set<Index> c = curves_of_uses(fc);
    cross.insert(c.begin(), c.end());
  }
  // Without a side face nothing is swept: every face is a cap (box_sphere_imprint.brep's 7/8
  // sphere, three quarter disks and the sphere, was routed "multisweep between 4 caps through 0
  // side faces", failed on the mesh and cost `geode mesh` a whole surface and volume run before
  // it went to Geode).
  if (side.empty()) { r.reason = "no side faces: every face is a cap"; return false; }
  if (!propagate(side, cross, along, r.reason)) return false;
  r.caps = caps;
  fill(side, cross, along, r);
  return true;
}

VolumeRoute classify_volume(const CadQuery& cad, Index volume, const RouteOptions& opt) {
  VolumeRoute r;
  std::vector<Index> faces = cad.faces_of_volume(volume);
  std::sort(faces.begin(), faces.end());
  std::vector<route::FaceCorners> corners;
  for (Index f : faces) corners.push_back(route::face_corners(cad, f, opt.corners));
  std::string why_not_map;
  if (opt.allow_map) {
    auto bad = std::find_if(corners.begin(), corners.end(),
                            [](const route::FaceCorners& fc) { return !fc.submappable(); });
    if (bad == corners.end()) {
      r.scheme = VolumeScheme::kMap;
      r.reason = "every face submaps (" + std::to_string(faces.size()) + " faces)";
      return r;
    }
    why_not_map = "face " + std::to_string(bad->face) + " does not submap";
  }
  if (opt.allow_sweep) {
    // Faces that are not four-sided can only be the source or the target.
    std::vector<Index> caps;
    for (const route::FaceCorners& fc : corners)
      if (!fc.four_sided()) caps.push_back(fc.face);
    std::vector<std::pair<Index, Index>> pairs;
    if (caps.size() == 2) {
      pairs.push_back({caps[0], caps[1]});
    } else if (caps.size() < 2) {
      for (Index a : faces)
        for (Index b : faces)
          if (a < b && (caps.empty() || a == caps[0] || b == caps[0])) pairs.push_back({a, b});
    }
    std::string last = caps.size() > 2 ? std::to_string(caps.size()) + " faces are not four-sided"
                                        : "no source/target pair";
    for (const auto& [a, b] : pairs) {
      VolumeRoute t;
      if (sweepable(cad, volume, a, b, corners, t)) {
        // Keep a shared face as the source: the target is the face the sweep re-meshes.
        t.target_shared = face_shared(cad, volume, b);
        VolumeRoute u;
        if (t.target_shared && !face_shared(cad, volume, a) &&
            sweepable(cad, volume, b, a, corners, u)) {
          t = u;
          t.target_shared = false;
        }
        t.scheme = VolumeScheme::kSweep;
        t.reason = "sweep from face " + std::to_string(t.source) + " to face " +
                   std::to_string(t.target) +
                   " through " + std::to_string(t.side_faces.size()) + " side faces" +
                   (why_not_map.empty() ? "" : "; not map: " + why_not_map);
        return t;
      }
      last = "faces " + std::to_string(a) + "->" + std::to_string(b) + ": " + t.reason;
    }
    // The rotational sweep before the multisweep, which also applies to a solid of revolution cut
    // into side faces (sg1_revolved: 4 annular caps, 8 half-revolution sides). The revolve meshes
    // one meridian section and turns it about the axis, so every hex of a layer has the same shape;
    // the multisweep between the annuli stretches its layers across the steps. Measured on
    // sg1_revolved (geode mesh --hexes, hexq agrees): at 8000 revolve 7,632 hexes, min 0.625, p1
    // 0.690 against multisweep 7,660, 0.362, 0.404; at 47316 (Geode's count floor there) revolve
    // 47,360, 0.596 against multisweep 49,954, 0.313 and --scheme geode 47,316, 0.272.
    if (opt.allow_revolve) {
      VolumeRoute rv;
      std::string why_not_revolve;
      if (route::revolvable(cad, volume, corners, rv.revolve_spec, rv.side_faces, why_not_revolve)) {
        rv.scheme = VolumeScheme::kSweep;
        rv.revolve = true;
        rv.reason = "revolve sweep about the axis through " + std::to_string(rv.side_faces.size()) +
                    " side faces, " + std::to_string(rv.revolve_spec.caps.size()) +
                    " annular caps re-meshed" + (why_not_map.empty() ? "" : "; not map: " + why_not_map);
        return rv;
      }
      last += "; not revolve: " + why_not_revolve;
    }

    VolumeRoute t;
    std::string why_not_multi;
    if (try_multisweep(cad, volume, caps, true, corners, t, why_not_multi)) {
      t.scheme = VolumeScheme::kSweep;
      t.reason = "multisweep between " + std::to_string(t.caps.size()) + " caps through " +
                 std::to_string(t.side_faces.size()) + " side faces" +
                 (why_not_map.empty() ? "" : "; not map: " + why_not_map);
      return t;
    }
    if (!why_not_multi.empty()) last += "; " + why_not_multi;
    r.reason = "not sweep: " + last;
  }
  if (!why_not_map.empty()) r.reason = "not map: " + why_not_map + "; " + r.reason;
  r.scheme = VolumeScheme::kGeode;
  return r;
}

}  // namespace geode
