// `geode refine MESH -o OUT --around plane:px,py,pz,nx,ny,nz|face:ID,... --sheets N`: R-adaptivity
// (mesher/grid/adapt.h), reached from cli/cmd_refine.cpp when --around is given.
#pragma once
#include <string>

namespace geode::cli {

struct RefineAroundArgs {
  std::string mesh, output, json, cad, around;
  int sheets = 3;  // new sheets on each side
  int threads = 1;
};

// Exit code: 0 ok, 1 usage, 2 bad input, 3 the result has invalid hexes (written for inspection),
// 4 internal.
int run_refine_around(const RefineAroundArgs& a);

}  // namespace geode::cli
