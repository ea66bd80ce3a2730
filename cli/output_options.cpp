// --report, --order and --quiet with progress and the end-of-run tables; see output_options.h.
#include "cli/output_options.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/command.h"
#include "cli/order2_output.h"
#include "cli/report.h"

namespace geode::cli {

void add_output_options(CLI::App* c, OutputOptions& o) {
  c->add_option("--report", o.report, "Write a self-contained HTML report (summary, histograms "
                "per block, worst elements, 3D view of the boundary coloured by quality)");
  add_order_option(c, o.order);
  c->add_flag("-q,--quiet", o.quiet, "No progress, summary or tables on stderr (errors only)");
}

OutputRun::OutputRun(const OutputOptions& options, StageClock& clock, Context& ctx)
    : options_(options), clock_(clock), progress_(options.quiet) {
  if (!progress_.enabled()) return;  // ctx.progress stays empty: stages skip their reports
  clock_.on_start = [this](const std::string& stage) {
    stage_ = stage;
    progress_.update(stage, 0.0);
  };
  // A library stage's fraction (e.g. "improve" inside the clock's "smoothed") on the clock stage's
  // line: one line per stage the user sees in the time table.
  ctx.progress = [this](std::string_view stage, double f) {
    progress_.update(stage_.empty() ? stage : std::string_view(stage_), f);
  };
  set_error_line_hook([this] { progress_.finish(); });
}

OutputRun::~OutputRun() {
  if (!progress_.enabled()) return;
  set_error_line_hook({});
  clock_.on_start = {};
}

Status OutputRun::report(const Mesh& mesh, nlohmann::json& j, const std::vector<double>* quality,
                         int threads) {
  if (options_.report.empty()) return Status::Ok();
  clock_.start("report");
  ReportOptions ro;
  ro.quality = quality;
  ro.threads = threads;
  add_resources(j, clock_);  // the page shows the times so far
  const Status s = write_html_report(options_.report, mesh, j, ro);
  clock_.stop();
  return s;
}

Status OutputRun::write(const std::string& path, Mesh& mesh, const CadQuery* cad, WriteOptions wo,
                        nlohmann::json& j, const Context& ctx) {
  Order2Output o2;  // must outlive write_mesh (wo.order2 points into it)
  if (options_.order == 2) {
    clock_.start("order2");
    const Status s = apply_order(options_.order, mesh, cad, o2, wo, j, ctx);
    if (!s.ok()) return s;
    if (s.code == StatusCode::kWarning) error_line(path + ": --order 2: " + s.message);
  }
  clock_.start("write");
  const Status s = write_mesh(path, mesh, wo);
  clock_.stop();
  return s;
}

void OutputRun::print_end(const nlohmann::json& j) {
  progress_.finish();
  progress_.print(summary_text(j) + quality_table(j) + stage_table(j, clock_.stage_names()));
}

}  // namespace geode::cli
