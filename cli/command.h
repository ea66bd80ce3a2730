// The `geode` subcommands. Each add_* registers one subcommand on the app and, when it is chosen,
// sets `run` to the function that does the work and returns the exit code (0 ok, 1 usage,
// 2 bad input, 3 meshing failed / invalid result, 4 internal error).
#pragma once
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace CLI { class App; }

namespace geode::cli {

using Runner = std::function<int()>;

void add_info(CLI::App& app, Runner& run);
void add_quality(CLI::App& app, Runner& run);
void add_mesh(CLI::App& app, Runner& run);
void add_debug(CLI::App& app, Runner& run);
void add_sheets(CLI::App& app, Runner& run);
void add_refine(CLI::App& app, Runner& run);
void add_surface(CLI::App& app, Runner& run);
void add_layers(CLI::App& app, Runner& run);
void add_fix_boundary(CLI::App& app, Runner& run);
void add_grid(CLI::App& app, Runner& run);
void add_graft(CLI::App& app, Runner& run);

// Writes the JSON to `dest`: "-" is stdout (and nothing else goes to stdout), "" does nothing,
// anything else is a file written atomically. Returns false (message on stderr) on failure.
bool emit_json(const nlohmann::json& j, const std::string& dest);

// One line on stderr, "geode: <message>".
void error_line(const std::string& message);
// Called by error_line before it writes (the live progress line ends there first); {} to clear.
void set_error_line_hook(std::function<void()> hook);

}  // namespace geode::cli
