#include "io/exodus_common.h"

#include <exodusII.h>

namespace geode::io {

void quiet_exodus() { ex_opts(EX_DEFAULT); }

std::string exodus_error() {
  const char* msg = nullptr;
  const char* func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  std::string s = func && *func ? std::string(func) + ": " : std::string();
  s += msg && *msg ? msg : "error " + std::to_string(code);
  for (char& c : s)
    if (c == '\n' || c == '\t') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

int quad_block_id(int base, int max_face, int face) {
  return face >= 0 ? base + face + 1 : base + max_face + 2;
}

}  // namespace geode::io
