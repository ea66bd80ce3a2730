#include "io/vtu_data.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "io/io_util.h"

namespace geode::io::vtu {

namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

bool parse_attributes(std::string_view s, Tag& t, std::string& error) {
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i >= s.size()) break;
    std::size_t eq = s.find('=', i);
    if (eq == std::string_view::npos) {
      error = "attribute without a value in <" + t.name + ">";
      return false;
    }
    std::string key(trim(s.substr(i, eq - i)));
    std::size_t q = eq + 1;
    while (q < s.size() && is_space(s[q])) ++q;
    if (q >= s.size() || (s[q] != '"' && s[q] != '\'')) {
      error = "unquoted attribute in <" + t.name + ">";
      return false;
    }
    std::size_t end = s.find(s[q], q + 1);
    if (end == std::string_view::npos) {
      error = "unterminated attribute in <" + t.name + ">";
      return false;
    }
    t.attr[key] = std::string(s.substr(q + 1, end - q - 1));
    i = end + 1;
  }
  return true;
}

}  // namespace

bool scan_tags(std::string_view xml, std::vector<Tag>& tags, std::string& error) {
  std::size_t i = xml.find('<');
  while (i != std::string_view::npos && i < xml.size()) {
    if (xml.compare(i, 4, "<!--") == 0) {
      std::size_t e = xml.find("-->", i + 4);
      if (e == std::string_view::npos) {
        error = "unterminated XML comment";
        return false;
      }
      i = xml.find('<', e + 3);
      continue;
    }
    std::size_t close = xml.find('>', i);
    if (close == std::string_view::npos) {
      error = "unterminated XML tag";
      return false;
    }
    std::string_view body = xml.substr(i + 1, close - i - 1);
    std::size_t next = xml.find('<', close + 1);
    if (!body.empty() && (body[0] == '?' || body[0] == '!')) {
      i = next;
      continue;
    }
    Tag t;
    if (!body.empty() && body[0] == '/') {
      t.closing = true;
      body.remove_prefix(1);
    }
    if (!body.empty() && body.back() == '/') {
      t.self_closing = true;
      body.remove_suffix(1);
    }
    std::size_t n = 0;
    while (n < body.size() && !is_space(body[n])) ++n;
    t.name = std::string(body.substr(0, n));
    if (t.name.empty()) {
      error = "empty XML tag";
      return false;
    }
    if (!parse_attributes(body.substr(n), t, error)) return false;
    std::size_t text_end = next == std::string_view::npos ? xml.size() : next;
    t.text = xml.substr(close + 1, text_end - close - 1);
    tags.push_back(std::move(t));
    i = next;
  }
  return true;
}

void base64_encode(std::string_view bytes, std::string& out) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  out.reserve(out.size() + (bytes.size() + 2) / 3 * 4);
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned t = (unsigned(static_cast<unsigned char>(bytes[i])) << 16) |
                       (unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                       unsigned(static_cast<unsigned char>(bytes[i + 2]));
    out += abc[t >> 18];
    out += abc[(t >> 12) & 63];
    out += abc[(t >> 6) & 63];
    out += abc[t & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 0) return;
  unsigned t = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
  if (rest == 2) t |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
  out += abc[t >> 18];
  out += abc[(t >> 12) & 63];
  out += rest == 2 ? abc[(t >> 6) & 63] : '=';
  out += '=';
}

std::size_t base64_decode(std::string_view text, std::size_t want, std::string& out) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::size_t i = 0;
  int group[4];
  int n = 0, pad = 0;
  while (i < text.size() && out.size() < want) {
    char c = text[i++];
    if (is_space(c)) continue;
    if (c == '=') {
      group[n++] = 0;
      ++pad;
    } else {
      int v = value(c);
      if (v < 0 || pad) return i - 1;  // not base64, or data after padding inside a group
      group[n++] = v;
    }
    if (n == 4) {
      unsigned triple = (unsigned(group[0]) << 18) | (unsigned(group[1]) << 12) |
                        (unsigned(group[2]) << 6) | unsigned(group[3]);
      char bytes[3] = {char(triple >> 16), char((triple >> 8) & 255), char(triple & 255)};
      out.append(bytes, static_cast<std::size_t>(3 - std::min(pad, 2)));
      n = 0;
      pad = 0;
    }
  }
  return i;
}

namespace {

int type_size(const std::string& t) {
  if (t == "Int8" || t == "UInt8") return 1;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int32" || t == "UInt32" || t == "Float32") return 4;
  if (t == "Int64" || t == "UInt64" || t == "Float64") return 8;
  return 0;
}

template <class T>
double load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

template <class T>
void convert_as(std::string& raw, bool swap, std::vector<double>& out) {
  const std::size_t n = raw.size() / sizeof(T);
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    char* p = raw.data() + k * sizeof(T);
    if (swap) std::reverse(p, p + sizeof(T));
    out[k] = load<T>(p);
  }
}

void convert(const std::string& type, std::string& raw, bool swap, std::vector<double>& out) {
  if (type == "Int8")
    convert_as<std::int8_t>(raw, swap, out);
  else if (type == "UInt8")
    convert_as<std::uint8_t>(raw, swap, out);
  else if (type == "Int16")
    convert_as<std::int16_t>(raw, swap, out);
  else if (type == "UInt16")
    convert_as<std::uint16_t>(raw, swap, out);
  else if (type == "Int32")
    convert_as<std::int32_t>(raw, swap, out);
  else if (type == "UInt32")
    convert_as<std::uint32_t>(raw, swap, out);
  else if (type == "Float32")
    convert_as<float>(raw, swap, out);
  else if (type == "Int64")
    convert_as<std::int64_t>(raw, swap, out);
  else if (type == "UInt64")
    convert_as<std::uint64_t>(raw, swap, out);
  else
    convert_as<double>(raw, swap, out);
}

std::uint64_t read_header(const std::string& b, const Encoding& enc) {
  std::string h = b.substr(0, static_cast<std::size_t>(enc.header_bytes));
  if (enc.big_endian) std::reverse(h.begin(), h.end());
  if (enc.header_bytes == 8) {
    std::uint64_t v;
    std::memcpy(&v, h.data(), 8);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, h.data(), 4);
  return v;
}

// Base64 payload (inline or appended): a header of the byte count, then the bytes.
bool decode_base64(std::string_view text, const Encoding& enc, std::string& raw,
                   std::string& error) {
  const std::size_t hb = static_cast<std::size_t>(enc.header_bytes);
  std::string buf;
  std::size_t used = base64_decode(text, hb, buf);
  if (buf.size() < hb) {
    error = "truncated base64 header";
    return false;
  }
  std::uint64_t n = read_header(buf, enc);
  // Four characters carry three bytes: refuse counts the remaining text cannot hold.
  if (n > (text.size() - used) / 4 * 3 + 3 + (buf.size() - hb)) {
    error = "base64 data shorter than its header says";
    return false;
  }
  base64_decode(text.substr(used), hb + n, buf);
  if (buf.size() < hb + n) {
    error = "truncated base64 data";
    return false;
  }
  raw = buf.substr(hb, static_cast<std::size_t>(n));
  return true;
}

}  // namespace

bool decode(const Tag& tag, const Encoding& enc, std::vector<double>& out, std::string& error) {
  auto get = [&](const char* k) {
    auto it = tag.attr.find(k);
    return it == tag.attr.end() ? std::string() : it->second;
  };
  const std::string type = get("type"), format = get("format").empty() ? "ascii" : get("format");
  const std::string name = get("Name");
  if (type_size(type) == 0) {
    error = "DataArray " + name + " has unsupported type '" + type + "'";
    return false;
  }
  if (format == "ascii") {
    TokenReader tr(tag.text);
    std::string_view tok;
    out.clear();
    while (tr.next(tok)) {
      double v;
      if (!parse_double(tok, v)) {
        error = "DataArray " + name + " holds a non-numeric value";
        return false;
      }
      out.push_back(v);
    }
    return true;
  }
  std::string raw;
  if (format == "binary") {
    if (!decode_base64(tag.text, enc, raw, error)) {
      error = "DataArray " + name + ": " + error;
      return false;
    }
  } else if (format == "appended") {
    std::int64_t off = 0;
    if (!parse_int(get("offset"), off) || off < 0) {
      error = "DataArray " + name + " has a bad offset";
      return false;
    }
    if (static_cast<std::uint64_t>(off) >= enc.appended.size()) {
      error = "DataArray " + name + " offset beyond the appended data";
      return false;
    }
    std::string_view rest = enc.appended.substr(static_cast<std::size_t>(off));
    if (enc.appended_base64) {
      if (!decode_base64(rest, enc, raw, error)) {
        error = "DataArray " + name + ": " + error;
        return false;
      }
    } else {
      const std::size_t hb = static_cast<std::size_t>(enc.header_bytes);
      if (rest.size() < hb) {
        error = "DataArray " + name + " truncated";
        return false;
      }
      std::uint64_t n = read_header(std::string(rest.substr(0, hb)), enc);
      if (n > rest.size() - hb) {
        error = "DataArray " + name + " truncated (header says " + std::to_string(n) + " bytes)";
        return false;
      }
      raw = std::string(rest.substr(hb, static_cast<std::size_t>(n)));
    }
  } else {
    error = "DataArray " + name + " has unknown format '" + format + "'";
    return false;
  }
  if (raw.size() % static_cast<std::size_t>(type_size(type)) != 0) {
    error = "DataArray " + name + " size is not a multiple of its type";
    return false;
  }
  convert(type, raw, enc.big_endian, out);
  return true;
}

}  // namespace geode::io::vtu
