// The analyst options every command that makes or rewrites a mesh shares (issue 9), in one place so
// `geode mesh`, `geode surface` and `geode quality` behave the same:
//   --report FILE.html   the self-contained HTML report (cli/report.h) of the linear mesh
//   --order 1|2          hex20/quad8 output with the mid-edge nodes on the CAD (cli/order2_output.h)
//   -q, --quiet          nothing on stderr but errors
// plus the live progress line on stderr (only on a terminal, cli/progress.h), one line per clock
// stage, and at the end the summary lines, the Gmsh-style quality table and the per-stage time
// table on stderr (also when stdout carries `--json -`).
//
// Usage in a command:
//   add_output_options(c, a->out);                       // when registering the subcommand
//   StageClock clock; Context ctx;
//   OutputRun run(a.out, clock, ctx);                    // progress on ctx and on every stage
//   ...
//   Status s = run.report(mesh, j, &quality, threads);   // --report (before --order 2 appends nodes)
//   s = run.write(path, mesh, &cad, wo, j, ctx);         // --order 2, then write_mesh
//   add_resources(j, clock); run.print_end(j);
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/progress.h"
#include "cli/summary.h"
#include "io/mesh_io.h"
#include "mesher/core/cad_query.h"
#include "mesher/core/context.h"
#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace CLI { class App; }

namespace geode::cli {

struct OutputOptions {
  std::string report;  // --report: HTML report path; "" for none
  int order = 1;       // --order: 1 (hex8, quad4) or 2 (hex20, quad8)
  bool quiet = false;  // --quiet: no progress, summary or tables on stderr
};

// Registers --report FILE, --order N and -q/--quiet on the subcommand.
void add_output_options(CLI::App* command, OutputOptions& options);

class OutputRun {
 public:
  // Hooks the progress line on ctx.progress, on every clock.start() and before every error_line()
  // (which then starts on a line of its own); `clock` and `ctx` must outlive this object.
  OutputRun(const OutputOptions& options, StageClock& clock, Context& ctx);
  ~OutputRun();
  OutputRun(const OutputRun&) = delete;
  OutputRun& operator=(const OutputRun&) = delete;

  const OutputOptions& options() const { return options_; }

  // --report: writes the HTML report of `mesh` (stage "report") with the summary `j` so far (its
  // times and memory are added first). `quality`: scaled Jacobian per hex (per quad when there are
  // no hexes), or null to compute it. Ok and nothing written without --report.
  Status report(const Mesh& mesh, nlohmann::json& j, const std::vector<double>* quality,
                int threads);

  // Writes `mesh` to `path` (stage "write"). With --order 2 first appends the mid-edge nodes,
  // projected onto `cad` when not null (stage "order2", adds "order2" to `j`); a warning of that
  // step (some mid-edge nodes kept straight) goes to stderr as one "geode: " line and the write
  // goes on. `mesh` keeps the appended nodes.
  Status write(const std::string& path, Mesh& mesh, const CadQuery* cad, WriteOptions wo,
               nlohmann::json& j, const Context& ctx);

  // Ends the live progress line, if any.
  void end_line() { progress_.finish(); }
  // Ends the progress line and, unless --quiet, prints the summary lines, the quality table and
  // the stage table to stderr.
  void print_end(const nlohmann::json& j);

 private:
  OutputOptions options_;
  StageClock& clock_;
  Progress progress_;
  std::string stage_;  // the clock's running stage, for the progress line
};

}  // namespace geode::cli
