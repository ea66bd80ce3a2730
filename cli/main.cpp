// geode: arguments -> options -> pipeline -> writers. Nothing else lives in cli/.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "cli/command.h"
#include "geometry/messages.h"

int main(int argc, char** argv) {
  CLI::App app{"geode: CAD-integrated all-hexahedral mesher (AGPL-3.0-or-later)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "geode 0.1.0");
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Print OCCT warnings and progress on stderr");
  geode::cli::Runner run;
  geode::cli::add_info(app, run);
  geode::cli::add_quality(app, run);
  geode::cli::add_mesh(app, run);
  geode::cli::add_debug(app, run);
  geode::cli::add_sheets(app, run);
  geode::cli::add_refine(app, run);
  geode::cli::add_surface(app, run);
  geode::cli::add_layers(app, run);
  geode::cli::add_fix_boundary(app, run);
  geode::cli::add_grid(app, run);
  geode::cli::add_graft(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);  // prints help or the usage error
    return rc == 0 ? 0 : 1;
  }
  try {
    geode::route_cad_messages(verbose);
    return run ? run() : 1;
  } catch (const std::exception& e) {
    geode::cli::error_line(std::string("internal error: ") + e.what());
    return 4;
  } catch (...) {
    geode::cli::error_line("internal error: unknown exception");
    return 4;
  }
}
