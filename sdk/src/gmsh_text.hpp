// Internal: line cursor over a Gmsh .msh text file and the parsed raw contents.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace softafford::detail {

/// A Gmsh element type: name, node count, dimension (from the Gmsh reference manual).
struct MshElementType {
  int type;
  const char* name;
  int nodes;
  int dimension;
};
/// nullptr for a type that is not in the table.
const MshElementType* mshElementType(int type);
/// "tetrahedra (type 4)", "elements of unknown type 77".
std::string mshTypeDescription(int type, std::int64_t count);

struct MshNode {
  std::int64_t id;
  std::array<double, 3> x;
  int line;
};
/// A kept element: triangle (type 2) or tetrahedron (type 4).
struct MshElement {
  std::int64_t id;
  int type;
  int line;
  std::array<std::int64_t, 4> nodes;
};
struct MshSkipped {
  std::int64_t count = 0;
  int first_line = 0;
};
struct MshContents {
  std::string version;  ///< "1", "2.2", "4.1"
  std::vector<MshNode> nodes;
  std::vector<MshElement> elements;
  std::map<int, MshSkipped> skipped;  ///< element type -> count of elements not kept
};

/// Non-blank lines of a file, split into whitespace-separated tokens; every error names the
/// file and the current line.
class MshText {
 public:
  MshText(std::string path, std::string_view text);

  /// Advances to the next non-blank line; false at the end of the file.
  bool next();
  /// next(), or an "unexpected end of file while reading WHAT" error.
  void require(const std::string& what);
  int lineNumber() const { return line_; }
  /// An upper bound on the number of lines after the current one (caps every count).
  std::int64_t linesLeft() const { return total_lines_ - line_; }
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t size() const { return tokens_.size(); }
  bool isSection() const {
    return !tokens_.empty() && tokens_[0].size() > 0 && tokens_[0][0] == '$';
  }
  /// The current line, printable and shortened, for messages.
  std::string excerpt() const;
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void failAt(int line, const std::string& message) const;
  /// Requires the current line to have exactly `count` tokens.
  void expectTokens(std::size_t count, const std::string& what) const;
  /// Token `i` as an integer / a real (NaN and Inf are returned, not rejected).
  std::int64_t integer(std::size_t i, const std::string& what) const;
  double real(std::size_t i, const std::string& what) const;
  /// A count in [0, linesLeft() * per_line]: bounded by what the rest of the file can hold.
  std::int64_t count(std::size_t i, const std::string& what, std::int64_t per_line = 1) const;

 private:
  std::string path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;       // number of the current line (1-based)
  int next_line_ = 1;  // number of the line starting at pos_
  std::int64_t total_lines_ = 0;
  std::string_view current_;
  std::vector<std::string_view> tokens_;
};

/// Section parsers: called with the cursor on the section's opening line, return with it on
/// the closing line. Version 1: $NOD / $ELM; 2.x: $Nodes / $Elements; 4.1: the same names.
void parseMsh1Nodes(MshText& text, MshContents& out);
void parseMsh1Elements(MshText& text, MshContents& out);
void parseMsh2Nodes(MshText& text, MshContents& out);
void parseMsh2Elements(MshText& text, MshContents& out);
void parseMsh4Nodes(MshText& text, MshContents& out);
void parseMsh4Elements(MshText& text, MshContents& out);

}  // namespace softafford::detail
