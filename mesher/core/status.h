// Graded results of a pipeline stage (after Mmg): the library never prints and never exits;
// cli/ maps a Status to a message and an exit code.
#pragma once
#include <string>
#include <utility>

namespace geode {

enum class StatusCode {
  kOk = 0,        // done
  kWarning,       // done and valid, but below a quality target (message says which)
  kBadInput,      // the input file or options are wrong (CLI exit 2)
  kFailed,        // meshing failed or the result is not valid (CLI exit 3)
  kInternal,      // a bug or an unexpected exception (CLI exit 4)
};

const char* to_string(StatusCode code);

struct Status {
  StatusCode code = StatusCode::kOk;
  std::string message;  // one line; names the file, entity or element where it failed

  bool ok() const { return code == StatusCode::kOk || code == StatusCode::kWarning; }
  static Status Ok() { return {}; }
  static Status Warning(std::string m) { return {StatusCode::kWarning, std::move(m)}; }
  static Status BadInput(std::string m) { return {StatusCode::kBadInput, std::move(m)}; }
  static Status Failed(std::string m) { return {StatusCode::kFailed, std::move(m)}; }
  static Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
};

// CLI exit code of a status: 0 ok, 2 bad input, 3 meshing failed / invalid, 4 internal.
int exit_code(const Status& s);

}  // namespace geode
