#include <sys/resource.h>

#include <fstream>
#include <iostream>

#include "cli/command.h"
#include "io/atomic_file.h"

namespace geode::cli {

namespace {
std::function<void()>& error_line_hook() {
  static std::function<void()> hook;  // one process, one command: set by OutputRun
  return hook;
}
}  // namespace

void set_error_line_hook(std::function<void()> hook) { error_line_hook() = std::move(hook); }

void error_line(const std::string& message) {
  if (error_line_hook()) error_line_hook()();
  std::cerr << "geode: " << message << "\n";
}

bool emit_json(const nlohmann::json& j, const std::string& dest) {
  if (dest.empty()) return true;
  const std::string text = j.dump(2) + "\n";
  if (dest == "-") {
    std::cout << text << std::flush;
    return true;
  }
  Status s = write_atomically(dest, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    return f ? Status::Ok() : Status::Failed(dest + ": cannot write the JSON summary");
  });
  if (!s.ok()) error_line(s.message);
  return s.ok();
}

}  // namespace geode::cli
