#include "mesher/core/status.h"

namespace geode {

const char* to_string(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kWarning: return "warning";
    case StatusCode::kBadInput: return "bad input";
    case StatusCode::kFailed: return "failed";
    case StatusCode::kInternal: return "internal error";
  }
  return "unknown";
}

int exit_code(const Status& s) {
  switch (s.code) {
    case StatusCode::kOk:
    case StatusCode::kWarning: return 0;
    case StatusCode::kBadInput: return 2;
    case StatusCode::kFailed: return 3;
    case StatusCode::kInternal: return 4;
  }
  return 4;
}

}  // namespace geode
