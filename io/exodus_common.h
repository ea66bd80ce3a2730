// Shared bits of the Exodus II reader and writer (SEACAS exodusII 6.02 C API).
#pragma once
#include <string>

namespace geode::io {

// Turns off the library's messages (ex_opts: no EX_VERBOSE, no EX_ABORT) so that errors reach us
// only as return codes. Process-wide setting of the library; called before every open/create.
void quiet_exodus();

// The last exodus error as "<function>: <message>", for a Status message.
std::string exodus_error();

// Element block ids of a mesh's quads: quads of CAD face f >= 0 go to block base + f + 1, quads
// of unknown face to base + max_face + 2, where base is the largest hex block id (0 if none).
int quad_block_id(int base, int max_face, int face);

}  // namespace geode::io
