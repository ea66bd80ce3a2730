// The one JSON summary schema of every command that makes or reads a mesh (README "JSON summary").
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesher/core/mesh.h"
#include "mesher/core/quality.h"
#include "mesher/core/validate.h"

namespace geode {
class CadModel;
}

namespace geode::cli {

// Wall time per named stage, in the order the stages ran, plus peak RSS when each ended.
class StageClock {
 public:
  StageClock();
  void start(std::string name);  // ends the running stage, if any
  void stop();
  nlohmann::json time_json() const;    // {"read": s, ..., "total": s}; a repeated stage summed
  std::vector<std::string> stage_names() const;  // each stage once, in the order it first ran
  nlohmann::json memory_json() const;  // {"read": MB, ...} peak RSS after each stage
  // Called with the stage name by every start() (the progress line hooks in here); may be empty.
  std::function<void(const std::string&)> on_start;

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point begin_, stage_begin_;
  std::string running_;
  std::vector<std::pair<std::string, double>> seconds_, rss_mb_;
};

double peak_rss_mb();

nlohmann::json stats_json(const Stats& s);
// The summary's `cad_distance` object (README "JSON summary") from a check_cad report.
nlohmann::json cad_distance_json(const CadCheckReport& d);
// The `conformity` and `boundary` objects of the mesh-making commands of issue 8 (grid, graft).
nlohmann::json conformity_json(const ConformityReport& c);
nlohmann::json boundary_json(const WatertightReport& w);
// `input`, `nodes`, `hexes`, `quads`, `blocks`, and `quality` (hexes) or `quad_quality` (quads).
nlohmann::json mesh_summary(const std::string& input, const Mesh& mesh, const HexQuality* hq,
                            const QuadQuality* qq);
// The summary's `volume` object {"mesh", "cad", "rel_error"}: the mesh's volume against a reference
// (rel_error signed, (mesh - reference) / reference; 0 when the reference is not positive).
nlohmann::json volume_json(double mesh_volume, double reference_volume);
// The same against the sum of the CAD volumes' mass properties (geode mesh, grid, quality --cad).
nlohmann::json volume_json(double mesh_volume, const CadModel& cad);
// Adds `time_s`, `memory_mb`, `peak_rss_mb`.
void add_resources(nlohmann::json& j, const StageClock& clock);

// A few human-readable lines of the summary, for stderr.
std::string summary_text(const nlohmann::json& j);

}  // namespace geode::cli
