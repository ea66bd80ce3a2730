// What every pipeline stage receives besides its input and options: where to log, how to report
// progress, when to stop, and how many threads it may use. No global state.
#pragma once
#include <functional>
#include <string_view>

namespace geode {

struct Context {
  int threads = 1;                                        // worker threads; results never depend on it
  std::function<void(std::string_view)> log;              // one line per call; may be empty
  std::function<void(std::string_view, double)> progress; // stage name, fraction done in [0,1]
  std::function<bool()> cancelled;                        // polled between work items

  void info(std::string_view line) const { if (log) log(line); }
  bool stop() const { return cancelled && cancelled(); }
};

}  // namespace geode
