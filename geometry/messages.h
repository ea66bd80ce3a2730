// OCCT's messenger prints transfer statistics to stdout; a CLI that prints JSON on stdout must
// route them away. Call once at startup: OCCT messages of level >= warning go to stderr when
// verbose, and nowhere otherwise.
#pragma once

namespace geode {

void route_cad_messages(bool verbose);

}  // namespace geode
