// Decoding of VTK XML DataArray payloads (ascii, inline base64 "binary", appended raw or base64),
// for the VTU reader. Uncompressed only.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace geode::io::vtu {

// A start or empty-element tag of the XML part of a VTK file, with the text that follows it up to
// the next tag (the inline payload of a DataArray).
struct Tag {
  std::string name;
  std::map<std::string, std::string> attr;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  std::string_view text;
};

// Splits the XML before <AppendedData> into tags; false (with `error`) on a malformed tag.
bool scan_tags(std::string_view xml, std::vector<Tag>& tags, std::string& error);

struct Encoding {
  bool big_endian = false;
  int header_bytes = 4;       // header_type UInt32 (the default) or UInt64
  std::string_view appended;  // bytes after the '_' of <AppendedData>, empty when none
  bool appended_base64 = false;
};

// Decodes the DataArray `tag` into doubles (every VTK scalar type; integers up to 2^53 exactly).
bool decode(const Tag& tag, const Encoding& enc, std::vector<double>& out, std::string& error);

// Appends the base64 encoding (RFC 4648, with padding) of `bytes` to `out`.
void base64_encode(std::string_view bytes, std::string& out);

// Decodes base64 from `text` (whitespace ignored, padding may end a group and decoding continues)
// until `want` bytes are in `out` or the text ends; returns the characters consumed.
std::size_t base64_decode(std::string_view text, std::size_t want, std::string& out);

}  // namespace geode::io::vtu
