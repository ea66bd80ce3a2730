// Atomic output: write to a temporary file beside the target, rename over it at the end.
#pragma once
#include <functional>
#include <string>

#include "mesher/core/status.h"

namespace geode {

// Calls write(tmp_path) with a fresh temporary path in the folder of `path`; if it returns ok the
// temporary file is renamed to `path`, otherwise (or on an exception) it is removed.
Status write_atomically(const std::string& path,
                        const std::function<Status(const std::string& tmp_path)>& write);

}  // namespace geode
