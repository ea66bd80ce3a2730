// Progress of long stages on stderr, for people watching a terminal. Only when stderr is a terminal
// (isatty) and not --quiet: piped or logged runs get no carriage-return noise, and stdout (where
// `--json -` goes) is never touched. Plus the per-stage time table and the Gmsh-style quality
// table printed at the end of a run (both silenced by --quiet as well).
//
// Usage in a command:
//   Progress progress(a.quiet);
//   Context ctx;
//   ctx.progress = progress.callback();   // stages report (name, fraction in [0, 1])
//   ...
//   progress.finish();                    // ends the last line
//   progress.print(stage_table(j) + quality_table(j));
#pragma once
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace geode::cli {

class Progress {
 public:
  // Enabled when !quiet and stderr is a terminal; `force` enables it whatever stderr is (tests).
  explicit Progress(bool quiet, bool force = false);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  bool quiet() const { return quiet_; }
  // Reports `fraction` of `stage` done. Redraws at most every 100 ms (and at 0 and 1) as
  // "\r  <stage> 42% 1.3 s" (no percentage while the stage has reported only 0); a new stage name
  // ends the previous line, redrawn with its final elapsed time. Thread-safe.
  void update(std::string_view stage, double fraction);
  // A callback for Context::progress that forwards to update() (the Progress must outlive it).
  std::function<void(std::string_view, double)> callback();
  // Ends the current line, if any.
  void finish();
  // Writes text to stderr unless quiet (tables; shown on pipes too, unlike the live line).
  void print(const std::string& text);

  // Where update() writes; stderr by default (tests capture it).
  std::function<void(const std::string&)> sink;

 private:
  using Clock = std::chrono::steady_clock;
  void draw(Clock::time_point now);      // the current stage's line; mutex_ held
  void end_line(Clock::time_point now);  // final redraw and newline, if a line is open
  bool quiet_ = false, enabled_ = false, open_line_ = false;
  double fraction_ = -1.0;               // last fraction > 0 of the stage, -1 before any
  std::string stage_;
  Clock::time_point stage_begin_, last_draw_;
  std::mutex mutex_;
};

// The summary's "time_s" as an aligned table, one stage a line with its share of the total.
std::string stage_table(const nlohmann::json& summary);
// The same with the stages named in `order` first, in that order (StageClock::stage_names()).
std::string stage_table(const nlohmann::json& summary, const std::vector<std::string>& order);
// The summary's scaled-Jacobian histogram as a table like Gmsh's "Statistics" window: one line per
// bin of 0.1 with the count and a bar, then min/mean/max and the inverted and invalid counts.
std::string quality_table(const nlohmann::json& summary);

}  // namespace geode::cli
