#include "io/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <random>

namespace geode {

namespace fs = std::filesystem;

Status write_atomically(const std::string& path,
                        const std::function<Status(const std::string& tmp_path)>& write) {
  fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec))
    return Status::BadInput(path + ": output path is a directory");
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir, ec))
    return Status::BadInput(path + ": output folder " + dir.string() + " does not exist");
  // Keep the extension last: some libraries pick a format from it.
  std::string tmp = (dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                            target.extension().string())).string();
  Status s;
  try {
    s = write(tmp);
  } catch (const std::exception& e) {
    s = Status::Internal(path + ": " + e.what());
  } catch (...) {
    s = Status::Internal(path + ": unknown exception while writing");
  }
  if (s.ok()) {
    fs::rename(tmp, target, ec);
    if (ec) s = Status::Failed(path + ": cannot rename the temporary file: " + ec.message());
  }
  if (!s.ok()) fs::remove(tmp, ec);
  return s;
}

}  // namespace geode
