// Progress lines and the end-of-run tables; see progress.h.
#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace geode::cli {

Progress::Progress(bool quiet, bool force)
    : quiet_(quiet), enabled_(!quiet && (force || ::isatty(STDERR_FILENO) == 1)) {
  sink = [](const std::string& s) { std::cerr << s << std::flush; };
}

Progress::~Progress() { finish(); }

void Progress::draw(Clock::time_point now) {
  const double s = std::chrono::duration<double>(now - stage_begin_).count();
  char buf[160];
  if (fraction_ >= 0.0)
    std::snprintf(buf, sizeof buf, "\r  %-32.32s %3d%% %8.1f s", stage_.c_str(),
                  static_cast<int>(std::floor(100.0 * fraction_)), s);
  else  // a stage that reports no fraction: its elapsed time only
    std::snprintf(buf, sizeof buf, "\r  %-32.32s      %8.1f s", stage_.c_str(), s);
  sink(buf);
  last_draw_ = now;
  open_line_ = true;
}

void Progress::update(std::string_view stage, double fraction) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  if (stage != stage_) {
    end_line(now);
    stage_ = std::string(stage);
    stage_begin_ = now;
    fraction_ = f > 0.0 ? f : -1.0;
    draw(now);
    return;
  }
  if (f > 0.0) fraction_ = f;
  if (f > 0.0 && f < 1.0 && now - last_draw_ < std::chrono::milliseconds(100)) return;
  draw(now);
}

void Progress::end_line(Clock::time_point now) {
  if (!open_line_) return;
  draw(now);  // the stage's final elapsed time
  sink("\n");
  open_line_ = false;
}

std::function<void(std::string_view, double)> Progress::callback() {
  if (!enabled_) return {};
  return [this](std::string_view stage, double f) { update(stage, f); };
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  end_line(Clock::now());
  stage_.clear();
}

void Progress::print(const std::string& text) {
  if (quiet_ || text.empty()) return;
  finish();
  std::cerr << text << std::flush;
}

std::string stage_table(const nlohmann::json& summary) { return stage_table(summary, {}); }

std::string stage_table(const nlohmann::json& summary, const std::vector<std::string>& order) {
  if (!summary.contains("time_s") || !summary["time_s"].is_object()) return {};
  const nlohmann::json& t = summary["time_s"];
  const double total = t.value("total", 0.0);
  std::vector<std::string> names;
  for (const std::string& n : order)
    if (t.contains(n)) names.push_back(n);
  for (const auto& item : t.items())  // the rest in the JSON's (alphabetical) order
    if (std::find(names.begin(), names.end(), item.key()) == names.end()) names.push_back(item.key());
  std::string o = "  stage                      time (s)   share\n";
  char buf[128];
  for (const std::string& name : names) {
    if (name == "total" || !t[name].is_number()) continue;
    const double s = t[name].get<double>();
    std::snprintf(buf, sizeof buf, "  %-24.24s %10.3f %6.1f%%\n", name.c_str(), s,
                  total > 0 ? 100.0 * s / total : 0.0);
    o += buf;
  }
  std::snprintf(buf, sizeof buf, "  %-24s %10.3f\n", "total", total);
  return o + buf;
}

std::string quality_table(const nlohmann::json& summary) {
  const char* key = summary.contains("quality") ? "quality"
                    : summary.contains("quad_quality") ? "quad_quality" : nullptr;
  if (!key) return {};
  const nlohmann::json& q = summary[key];
  const nlohmann::json& s = q["scaled_jacobian"];
  if (!s.contains("histogram")) return {};
  std::vector<std::size_t> hist;  // stats_json: [{"lo", "hi", "count"}, ...], bins of 0.1
  for (const nlohmann::json& bin : s["histogram"]) hist.push_back(bin.value("count", std::size_t(0)));
  const std::size_t top = hist.empty() ? 0 : *std::max_element(hist.begin(), hist.end());
  std::string o = std::string("  scaled Jacobian (") + (q.contains("invalid") ? "hexes" : "quads") +
                  ")   count\n";
  char buf[160];
  bool started = false;
  for (std::size_t b = 0; b < hist.size(); ++b) {
    started = started || hist[b] > 0;
    if (!started) continue;  // skip the empty bins below the minimum
    const int bar = top ? static_cast<int>(std::lround(40.0 * double(hist[b]) / double(top))) : 0;
    std::snprintf(buf, sizeof buf, "  [%5.2f, %5.2f%c %10zu  %s\n", -1.0 + 0.1 * double(b),
                  -0.9 + 0.1 * double(b), b + 1 == hist.size() ? ']' : ')', hist[b],
                  std::string(bar, '#').c_str());
    o += buf;
  }
  std::snprintf(buf, sizeof buf, "  min %.4f  mean %.4f  max %.4f  inverted %zu", s.value("min", 0.0),
                s.value("mean", 0.0), s.value("max", 0.0), q.value("inverted", std::size_t(0)));
  o += buf;
  if (q.contains("invalid")) o += "  invalid " + std::to_string(q["invalid"].get<std::size_t>());
  return o + "\n";
}

}  // namespace geode::cli
