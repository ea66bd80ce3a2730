// Style, tables and script of the HTML report; see report_page.h.
#include "cli/report_page.h"

#include <cstdio>

#include "cli/report.h"

namespace geode::cli {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return o;
}

std::string cell(const nlohmann::json& v) {
  if (v.is_number_float()) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v.get<double>());
    return b;
  }
  if (v.is_string()) return esc(v.get<std::string>());
  return esc(v.dump());
}

// One two-column table of the scalar members of `obj` listed in `keys` (missing ones skipped).
std::string kv_table(const char* caption, const nlohmann::json& obj,
                     std::initializer_list<std::pair<const char*, const char*>> keys) {
  std::string rows;
  for (const auto& [key, label] : keys)
    if (obj.contains(key) && !obj[key].is_structured())
      rows += "<tr><th>" + std::string(label) + "</th><td>" + cell(obj[key]) + "</td></tr>";
  if (rows.empty()) return {};
  return "<table class=\"kv\"><caption>" + std::string(caption) + "</caption>" + rows + "</table>\n";
}

std::string quality_row(const char* what, const nlohmann::json& q) {
  const nlohmann::json& s = q["scaled_jacobian"];
  std::string r = "<tr><th>" + std::string(what) + "</th>";
  for (const char* k : {"count", "min", "p1", "p5", "median", "mean", "max", "below_0.2", "below_0.3"})
    r += "<td>" + (s.contains(k) ? cell(s[k]) : "") + "</td>";
  r += "<td>" + (q.contains("inverted") ? cell(q["inverted"]) : "") + "</td><td>" +
       (q.contains("invalid") ? cell(q["invalid"]) : "-") + "</td></tr>";
  return r;
}

}  // namespace

std::string summary_tables(const nlohmann::json& j) {
  std::string s = "<section id=\"summary\"><h2>Summary</h2>\n<div class=\"row\">";
  s += kv_table("Mesh", j, {{"input", "input"}, {"nodes", "nodes"}, {"hexes", "hexes"},
                            {"quads", "quads"}, {"peak_rss_mb", "peak RSS (MB)"}});
  if (j.contains("cad_distance"))
    s += kv_table("Distance to the CAD", j["cad_distance"],
                  {{"max_rel", "max / bbox diagonal"}, {"mean_rel", "mean / bbox diagonal"},
                   {"max_abs", "max (model units)"}, {"nodes", "boundary nodes"},
                   {"off_owner", "nodes off their owner"},
                   {"projection_failures", "projection failures"}});
  if (j.contains("volume"))
    s += kv_table("Volume", j["volume"], {{"mesh", "mesh"}, {"cad", "CAD"}, {"rel_error", "relative error"}});
  if (j.contains("conformity"))
    s += kv_table("Conformity", j["conformity"], {{"ok", "conformal"}, {"boundary_faces", "boundary faces"},
                                                 {"nonmanifold_faces", "non-manifold faces"},
                                                 {"duplicate_nodes", "duplicate nodes"}});
  if (j.contains("boundary"))
    s += kv_table("Boundary", j["boundary"], {{"closed", "closed"}, {"oriented", "oriented"},
                                             {"open_edges", "open edges"},
                                             {"euler_characteristic", "Euler characteristic"}});
  if (j.contains("order2"))
    s += kv_table("Second order", j["order2"], {{"edges", "mid-edge nodes"}, {"on_curve", "on curves"},
                                               {"on_face", "on faces"}, {"in_volume", "in the volume"},
                                               {"max_move_rel", "max move / edge length"}});
  s += "</div>\n";
  if (j.contains("quality") || j.contains("quad_quality")) {
    s += "<table class=\"data\"><caption>Scaled Jacobian (Verdict, SAND2007-1751)</caption><thead><tr>"
         "<th></th><th>count</th><th>min</th><th>p1</th><th>p5</th><th>median</th><th>mean</th>"
         "<th>max</th><th>&lt; 0.2</th><th>&lt; 0.3</th><th>inverted</th><th>invalid</th></tr></thead>";
    if (j.contains("quality")) s += quality_row("hexes", j["quality"]);
    if (j.contains("quad_quality")) s += quality_row("quads", j["quad_quality"]);
    s += "</table>\n";
  }
  if (j.contains("blocks") && j["blocks"].is_array() && !j["blocks"].empty()) {
    s += "<table class=\"data\"><caption>Blocks</caption><thead><tr><th>id</th><th>name</th>"
         "<th>CAD volume</th><th>scheme</th><th>hexes</th></tr></thead>";
    for (const nlohmann::json& b : j["blocks"]) {
      s += "<tr>";
      for (const char* k : {"id", "name", "volume", "scheme", "hexes"})
        s += "<td>" + (b.contains(k) ? cell(b[k]) : "") + "</td>";
      s += "</tr>";
    }
    s += "</table>\n";
  }
  if (j.contains("time_s") && j["time_s"].is_object()) {
    s += "<table class=\"data\"><caption>Time per stage (s)</caption><tr>";
    for (const auto& [k, v] : j["time_s"].items()) s += "<th>" + esc(k) + "</th>";
    s += "</tr><tr>";
    for (const auto& [k, v] : j["time_s"].items()) s += "<td>" + cell(v) + "</td>";
    s += "</tr></table>\n";
  }
  return s + "</section>\n";
}

std::string view_controls() {
  std::string legend;
  for (int i = 0; i <= 20; ++i) legend += "<span style=\"background:" + quality_colour(-1.0 + 0.1 * i) + "\"></span>";
  return "<div class=\"controls\"><label>show faces with scaled Jacobian &le; <input id=\"thr\" "
         "type=\"range\" min=\"-1\" max=\"1\" step=\"0.01\" value=\"1\"> <output id=\"thrv\">1.00"
         "</output></label> <label><input id=\"edges\" type=\"checkbox\" checked> edges</label> "
         "<button id=\"reset\">reset view</button> <span id=\"shown\"></span>"
         "<div class=\"legend\"><b>-1</b>" + legend + "<b>1</b></div></div>\n";
}

const char* report_css() {
  return R"CSS(
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;background:#fff;max-width:1300px}
h1{font-size:1.4em;margin:.2em 0}h2{font-size:1.15em;margin:1.2em 0 .4em;border-bottom:1px solid #ddd}
.row{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}
table{border-collapse:collapse;margin:.4em 0 .8em}caption{text-align:left;font-weight:600;padding:.2em 0}
th,td{padding:.15em .6em;border-bottom:1px solid #eee;text-align:right;font-variant-numeric:tabular-nums}
table.kv th{text-align:left;font-weight:normal;color:#555}
table.data tbody tr{cursor:pointer}table.data tbody tr:hover{background:#f3f7ff}
#view{width:100%;height:520px;border:1px solid #ccc;background:#f7f7f7;position:relative}
.controls{margin:.3em 0;display:flex;flex-wrap:wrap;gap:1em;align-items:center}
.legend span{display:inline-block;width:12px;height:12px}.legend b{font-weight:normal;margin:0 .3em}
figure.hist{display:inline-block;margin:.3em 1em .3em 0}figcaption{font-size:.9em;color:#444}
svg text.count{font-size:9px;text-anchor:middle;fill:#333}svg text.tick{font-size:11px;text-anchor:middle}
svg text.axis{font-size:12px;text-anchor:middle}.note{color:#666;font-size:.9em}
pre{background:#f6f6f6;padding:.6em;overflow:auto;max-height:30em}
)CSS";
}

const char* report_script() {
  return R"JS(
(function () {
  'use strict';
  var el = document.getElementById('view');
  var D = JSON.parse(document.getElementById('geode-view-data').textContent);
  var stops = [[-1, 0x5e, 0x1f, 0x7a], [0, 0xb2, 0x18, 0x2b], [0.2, 0xef, 0x65, 0x48],
               [0.4, 0xfd, 0xae, 0x61], [0.6, 0xfe, 0xe0, 0x8b], [0.8, 0xa6, 0xd9, 0x6a],
               [1, 0x1a, 0x98, 0x50]];
  function colour(q, out, o) {  // same scale as quality_colour() in cli/report.cpp
    var v = isFinite(q) ? Math.max(-1, Math.min(1, q)) : -1, i = 0;
    while (i + 2 < stops.length && v > stops[i + 1][0]) i++;
    var a = stops[i], b = stops[i + 1], t = (v - a[0]) / (b[0] - a[0]);
    for (var c = 0; c < 3; c++) out[o + c] = (a[c + 1] + t * (b[c + 1] - a[c + 1])) / 255;
  }
  function decode(s, T) {
    var bin = atob(s), u = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
    return new T(u.buffer);
  }
  function say(msg) { el.innerHTML = '<p class="note" style="padding:1em">' + msg + '</p>'; }
  if (!window.THREE) { say('This geode was built without three.js (Debian libjs-three): no 3D view.'); console.log('geode-report: no three.js'); return; }
  var renderer;
  try { renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true}); }
  catch (e) { say('WebGL is not available in this browser, so there is no 3D view.'); console.log('geode-report: no WebGL'); return; }
  var P = decode(D.positions, Float32Array), F = decode(D.faces, Uint32Array), Q = decode(D.quality, Float32Array);
  var nf = Q.length, pos = new Float32Array(nf * 18), col = new Float32Array(nf * 18), epos = new Float32Array(nf * 24);
  var tri = [0, 1, 2, 0, 2, 3], edge = [0, 1, 1, 2, 2, 3, 3, 0], rgb = [0, 0, 0];
  for (var f = 0; f < nf; f++) {
    colour(Q[f], rgb, 0);
    for (var k = 0; k < 6; k++) {
      var n = F[4 * f + tri[k]], o = 18 * f + 3 * k;
      pos[o] = P[3 * n]; pos[o + 1] = P[3 * n + 1]; pos[o + 2] = P[3 * n + 2];
      col[o] = rgb[0]; col[o + 1] = rgb[1]; col[o + 2] = rgb[2];
    }
    for (k = 0; k < 8; k++) {
      n = F[4 * f + edge[k]]; o = 24 * f + 3 * k;
      epos[o] = P[3 * n]; epos[o + 1] = P[3 * n + 1]; epos[o + 2] = P[3 * n + 2];
    }
  }
  var geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
  geo.computeVertexNormals();
  var mesh = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({vertexColors: THREE.VertexColors, side: THREE.DoubleSide,
                                                               polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1}));
  var egeo = new THREE.BufferGeometry();
  egeo.setAttribute('position', new THREE.BufferAttribute(epos, 3));
  var lines = new THREE.LineSegments(egeo, new THREE.LineBasicMaterial({color: 0x333333, transparent: true, opacity: 0.35}));
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf7f7f7);
  scene.add(mesh); scene.add(lines);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  var R = D.radius > 0 ? D.radius : 1;
  var camera = new THREE.PerspectiveCamera(35, 1, R / 1000, R * 100);
  var light = new THREE.DirectionalLight(0xffffff, 0.6);
  camera.add(light); scene.add(camera);
  el.appendChild(renderer.domElement);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  function home() {
    controls.target.set(0, 0, 0);
    camera.position.set(1.6 * R, 1.2 * R, 2.4 * R);
    camera.up.set(0, 0, 1);
    controls.update();
  }
  function size() {
    var w = el.clientWidth, h = el.clientHeight;
    renderer.setSize(w, h); camera.aspect = w / h; camera.updateProjectionMatrix();
  }
  function draw() { renderer.render(scene, camera); }
  var thr = document.getElementById('thr'), thrv = document.getElementById('thrv');
  function filter() {  // faces are sorted by quality: the shown ones are a prefix
    var t = parseFloat(thr.value), lo = 0, hi = nf;
    while (lo < hi) { var m = (lo + hi) >> 1; if (Q[m] <= t) lo = m + 1; else hi = m; }
    geo.setDrawRange(0, 6 * lo); egeo.setDrawRange(0, 8 * lo);
    thrv.textContent = t.toFixed(2);
    document.getElementById('shown').textContent = lo + ' of ' + D.faces_total + ' boundary faces shown';
    draw();
  }
  thr.addEventListener('input', filter);
  document.getElementById('edges').addEventListener('change', function (e) { lines.visible = e.target.checked; draw(); });
  document.getElementById('reset').addEventListener('click', function () { home(); draw(); });
  controls.addEventListener('change', draw);
  window.addEventListener('resize', function () { size(); draw(); });
  var rows = document.querySelectorAll('#worst tbody tr');
  for (var r = 0; r < rows.length; r++) rows[r].addEventListener('click', function () {
    var c = D.center, x = parseFloat(this.dataset.x) - c[0], y = parseFloat(this.dataset.y) - c[1], z = parseFloat(this.dataset.z) - c[2];
    var d = camera.position.clone().sub(controls.target).normalize().multiplyScalar(0.35 * R);
    controls.target.set(x, y, z); camera.position.set(x + d.x, y + d.y, z + d.z); controls.update();
    el.scrollIntoView({behavior: 'smooth'});
  });
  size(); home(); filter();
  console.log('geode-report: drew ' + nf + ' faces');
})();
)JS";
}

}  // namespace geode::cli
