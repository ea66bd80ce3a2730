#include "io/io_util.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace geode::io {

namespace fs = std::filesystem;

Status load_file(const std::string& path, std::string& text, std::uint64_t max_bytes) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Status::BadInput(path + ": no such file");
  if (fs::is_directory(st)) return Status::BadInput(path + ": is a directory, not a mesh file");
  std::uint64_t size = fs::file_size(path, ec);
  if (ec) return Status::BadInput(path + ": cannot read the file size: " + ec.message());
  if (size == 0) return Status::BadInput(path + ": the file is empty");
  if (size > max_bytes) return Status::BadInput(path + ": the file is too large to read");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::BadInput(path + ": cannot open the file for reading");
  text.resize(static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size)
    return Status::BadInput(path + ": cannot read the whole file");
  return Status::Ok();
}

void append_double(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact round trip (C++17)
  out.append(buf, r.ptr);
}

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  // from_chars rejects "nan"/"inf" spellings written by some tools in upper case; accept those.
  std::string u = to_upper(s);
  if (u == "NAN" || u == "-NAN") {
    v = std::nan("");
    return true;
  }
  if (u == "INF" || u == "INFINITY") {
    v = HUGE_VAL;
    return true;
  }
  if (u == "-INF" || u == "-INFINITY") {
    v = -HUGE_VAL;
    return true;
  }
  return false;
}

bool parse_int(std::string_view s, std::int64_t& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string to_upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::vector<std::string_view> split(std::string_view s, std::string_view seps, bool skip_empty) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i < s.size() && seps.find(s[i]) == std::string_view::npos) continue;
    std::string_view tok = trim(s.substr(start, i - start));
    if (!tok.empty() || !skip_empty) out.push_back(tok);
    start = i + 1;
  }
  return out;
}

bool TokenReader::next(std::string_view& tok) {
  while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  if (pos_ >= text_.size()) return false;
  std::size_t start = pos_;
  while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  tok = text_.substr(start, pos_ - start);
  return true;
}

bool TokenReader::next_int(std::int64_t& v) {
  std::string_view t;
  return next(t) && parse_int(t, v);
}

bool TokenReader::next_double(double& v) {
  std::string_view t;
  return next(t) && parse_double(t, v);
}

bool TokenReader::rest_of_line(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end < text_.size() ? end + 1 : end;
  if (end < text_.size()) ++line_;
  return true;
}

bool TokenReader::at_end() {
  while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  return pos_ >= text_.size();
}

Index cad_face_of_name(std::string_view name) {
  if (name.size() < 5 || name.substr(0, 4) != "face") return kNone;
  std::int64_t v = 0;
  if (!parse_int(name.substr(4), v) || v < 0 || v > INT32_MAX || name[4] == '+') return kNone;
  return static_cast<Index>(v);
}

void complete_read_mesh(Mesh& mesh) {
  if (mesh.hex_block.size() != mesh.hexes.size()) {
    mesh.hex_block.assign(mesh.hexes.size(), 0);
    if (mesh.blocks.empty() && !mesh.hexes.empty()) {
      Block b;
      b.id = 1;
      b.name = "block1";
      b.scheme = "read";
      mesh.blocks.push_back(b);
    }
  }
  if (mesh.quad_face.size() != mesh.quads.size()) mesh.quad_face.assign(mesh.quads.size(), kNone);
  // Block ids must be positive and distinct (write_mesh relies on it): renumber offenders.
  Index max_id = 0;
  for (const Block& b : mesh.blocks) max_id = std::max(max_id, b.id);
  for (std::size_t i = 0; i < mesh.blocks.size(); ++i) {
    bool dup = mesh.blocks[i].id <= 0;
    for (std::size_t j = 0; j < i && !dup; ++j) dup = mesh.blocks[j].id == mesh.blocks[i].id;
    if (dup) mesh.blocks[i].id = ++max_id;
  }
}

namespace {

template <std::size_t N>
Status check_elements(const std::string& path, const std::vector<std::array<Index, N>>& elems,
                      Index num_nodes, const char* what) {
  for (std::size_t e = 0; e < elems.size(); ++e)
    for (Index n : elems[e])
      if (n < 0 || n >= num_nodes)
        return Status::BadInput(path + ": " + what + " " + std::to_string(e + 1) +
                                " refers to node " + std::to_string(std::int64_t(n) + 1) +
                                ", outside 1.." + std::to_string(num_nodes));
  return Status::Ok();
}

}  // namespace

Status check_read_mesh(const std::string& path, const Mesh& mesh) {
  const Nodes& nd = mesh.nodes;
  const std::size_t n = nd.x.size();
  if (nd.y.size() != n || nd.z.size() != n || nd.owner_dim.size() != n || nd.owner_id.size() != n ||
      nd.u.size() != n || nd.v.size() != n)
    return Status::Internal(path + ": node arrays of different sizes after reading");
  if (mesh.hexes.empty() && mesh.quads.empty())
    return Status::BadInput(path + ": the file holds no hexahedra or quadrilaterals");
  if (n == 0) return Status::BadInput(path + ": the file holds no nodes");
  Status s = check_elements(path, mesh.hexes, nd.size(), "hex");
  if (!s.ok()) return s;
  s = check_elements(path, mesh.quads, nd.size(), "quad");
  if (!s.ok()) return s;
  if (mesh.hex_block.size() != mesh.hexes.size() || mesh.quad_face.size() != mesh.quads.size())
    return Status::Internal(path + ": element arrays of different sizes after reading");
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    if (mesh.hex_block[h] < 0 || mesh.hex_block[h] >= static_cast<Index>(mesh.blocks.size()))
      return Status::Internal(path + ": hex " + std::to_string(h + 1) + " has no block");
  for (const SideSet& ss : mesh.side_sets) {
    if (ss.hex.size() != ss.side.size())
      return Status::Internal(path + ": side set arrays of different sizes");
    for (std::size_t k = 0; k < ss.hex.size(); ++k)
      if (ss.hex[k] < 0 || ss.hex[k] >= mesh.num_hexes() || ss.side[k] < 0 || ss.side[k] > 5)
        return Status::BadInput(path + ": side set " + std::to_string(ss.id) + " entry " +
                                std::to_string(k + 1) + " is not a hex side");
  }
  for (const NodeSet& ns : mesh.node_sets)
    for (Index v : ns.nodes)
      if (v < 0 || v >= nd.size())
        return Status::BadInput(path + ": node set " + std::to_string(ns.id) + " refers to node " +
                                std::to_string(std::int64_t(v) + 1) + ", outside 1.." +
                                std::to_string(nd.size()));
  return Status::Ok();
}

}  // namespace geode::io
