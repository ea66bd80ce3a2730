// Helpers shared by the readers and writers of io/: whole-file loading with a size check, exact
// number formatting and locale-free parsing, and the checks every reader runs on its result.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesher/core/mesh.h"
#include "mesher/core/status.h"

namespace geode::io {

// Reads the whole file at `path` into `text`. BadInput "<path>: ..." when it is missing, a
// folder, empty, unreadable or larger than max_bytes (default 8 GiB).
Status load_file(const std::string& path, std::string& text,
                 std::uint64_t max_bytes = std::uint64_t(8) << 30);

// The shortest decimal string that reads back as exactly `v` (std::to_chars); "nan"/"inf" as is.
std::string format_double(double v);
void append_double(std::string& out, double v);
void append_int(std::string& out, std::int64_t v);

// Locale-free parsing of a whole token (leading '+' allowed, surrounding blanks not).
bool parse_double(std::string_view s, double& v);
bool parse_int(std::string_view s, std::int64_t& v);

// Splits `s` at any of `seps`, dropping empty tokens when skip_empty (whitespace-separated text)
// and trimming blanks around each token.
std::vector<std::string_view> split(std::string_view s, std::string_view seps, bool skip_empty);
std::string_view trim(std::string_view s);
std::string to_upper(std::string_view s);

// Cursor over whitespace-separated tokens of a text buffer; counts lines for messages.
class TokenReader {
 public:
  explicit TokenReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& tok);  // false at end of text
  bool next_int(std::int64_t& v);    // false at end or when the token is not an integer
  bool next_double(double& v);
  // Reads the rest of the current line (without the newline), false at end of text.
  bool rest_of_line(std::string_view& line);
  bool at_end();
  std::size_t line() const { return line_; }
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// "face12" -> 12; kNone when the name is not "face" followed by a non-negative integer.
Index cad_face_of_name(std::string_view name);

// Checks a mesh just read: at least one element, every node index, block index and side in range,
// node arrays of equal size. BadInput "<path>: ..." naming the first offending element.
Status check_read_mesh(const std::string& path, const Mesh& mesh);

// Fills missing per-element arrays of a mesh just read: hex_block (block 0, created if needed)
// and quad_face (kNone); node owners default to kNone via Nodes::resize. Block ids that are not
// positive or repeat an earlier one get new ids above the largest.
void complete_read_mesh(Mesh& mesh);

}  // namespace geode::io
