// The fixed parts of the HTML report (cli/report.h): style, summary tables, the 3D view's controls
// and script, and three.js as inlined at build time.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace geode::cli {

const char* report_css();
const char* report_script();       // reads #geode-view-data, draws into #view (needs THREE)
std::string view_controls();       // threshold slider, edges toggle, legend
std::string summary_tables(const nlohmann::json& summary);

// three.min.js and examples/js/controls/OrbitControls.js of libjs-three, or "" when cmake did not
// find them (generated three_js.cpp).
const char* three_js();
const char* orbit_controls_js();

}  // namespace geode::cli
