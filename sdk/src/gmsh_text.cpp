// Line cursor over Gmsh .msh text and the Gmsh element type table.
#include <algorithm>
#include <charconv>
#include <sstream>

#include "gmsh_text.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::detail {
namespace {

constexpr std::size_t kMaxTokensPerLine = 1024;  // the largest Gmsh element has 125 nodes

constexpr MshElementType kTypes[] = {
    {1, "line", 2, 1},
    {2, "triangle", 3, 2},
    {3, "quadrangle", 4, 2},
    {4, "tetrahedron", 4, 3},
    {5, "hexahedron", 8, 3},
    {6, "prism", 6, 3},
    {7, "pyramid", 5, 3},
    {8, "3-node line", 3, 1},
    {9, "6-node triangle", 6, 2},
    {10, "9-node quadrangle", 9, 2},
    {11, "10-node tetrahedron", 10, 3},
    {12, "27-node hexahedron", 27, 3},
    {13, "18-node prism", 18, 3},
    {14, "14-node pyramid", 14, 3},
    {15, "point", 1, 0},
    {16, "8-node quadrangle", 8, 2},
    {17, "20-node hexahedron", 20, 3},
    {18, "15-node prism", 15, 3},
    {19, "13-node pyramid", 13, 3},
    {20, "9-node triangle", 9, 2},
    {21, "10-node triangle", 10, 2},
    {22, "12-node triangle", 12, 2},
    {23, "15-node triangle", 15, 2},
    {24, "15-node incomplete triangle", 15, 2},
    {25, "21-node triangle", 21, 2},
    {26, "4-node edge", 4, 1},
    {27, "5-node edge", 5, 1},
    {28, "6-node edge", 6, 1},
    {29, "20-node tetrahedron", 20, 3},
    {30, "35-node tetrahedron", 35, 3},
    {31, "56-node tetrahedron", 56, 3},
    {92, "64-node hexahedron", 64, 3},
    {93, "125-node hexahedron", 125, 3},
};

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

}  // namespace

const MshElementType* mshElementType(int type) {
  for (const auto& t : kTypes)
    if (t.type == type) return &t;
  return nullptr;
}

std::string mshTypeDescription(int type, std::int64_t count) {
  const MshElementType* t = mshElementType(type);
  std::ostringstream out;
  out << count << " ";
  if (t)
    out << t->name << (count == 1 ? "" : "s") << " (type " << type << ")";
  else
    out << "element" << (count == 1 ? "" : "s") << " of unknown type " << type;
  return out.str();
}

MshText::MshText(std::string path, std::string_view text) : path_(std::move(path)), text_(text) {
  // Lines end with LF, CRLF or a lone CR (old Mac files): a line break is an LF, or a CR
  // not followed by an LF.
  total_lines_ = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')))
      ++total_lines_;
}

bool MshText::next() {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find_first_of("\r\n", pos_);
    if (end == std::string_view::npos) end = text_.size();
    current_ = text_.substr(pos_, end - pos_);
    line_ = next_line_++;
    pos_ = end + 1;
    if (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n') ++pos_;
    tokens_.clear();
    std::size_t i = 0;
    while (i < current_.size()) {
      while (i < current_.size() && isBlank(current_[i])) ++i;
      const std::size_t start = i;
      while (i < current_.size() && !isBlank(current_[i])) ++i;
      if (i > start) {
        if (tokens_.size() == kMaxTokensPerLine)
          fail("line has more than " + std::to_string(kMaxTokensPerLine) +
               " fields (the largest Gmsh element has 125 nodes: not a Gmsh .msh file?)");
        tokens_.push_back(current_.substr(start, i - start));
      }
    }
    if (!tokens_.empty()) return true;
  }
  tokens_.clear();
  current_ = {};
  line_ = next_line_;
  return false;
}

void MshText::require(const std::string& what) {
  if (!next()) fail("unexpected end of file while reading " + what + " (file truncated?)");
}

std::string MshText::excerpt() const {
  std::string out;
  for (char c : current_.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 32 && u < 127) ? c : '?';
  }
  if (current_.size() > 40) out += "...";
  return out;
}

void MshText::fail(const std::string& message) const {
  failAt(line_, message);
}

void MshText::failAt(int line, const std::string& message) const {
  throw MeshError(path_ + ":" + std::to_string(line) + ": " + message);
}

void MshText::expectTokens(std::size_t count, const std::string& what) const {
  if (tokens_.size() != count)
    fail("expected " + what + " (" + std::to_string(count) + " fields), got '" + excerpt() + "'");
}

std::int64_t MshText::integer(std::size_t i, const std::string& what) const {
  if (i >= tokens_.size()) fail("missing " + what + " in '" + excerpt() + "'");
  const std::string_view token = tokens_[i];
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size())
    fail("expected an integer " + what + ", got '" + excerpt() + "'");
  return value;
}

double MshText::real(std::size_t i, const std::string& what) const {
  if (i >= tokens_.size()) fail("missing " + what + " in '" + excerpt() + "'");
  std::string_view token = tokens_[i];
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error == std::errc::result_out_of_range)
    fail(what + " '" + std::string(token.substr(0, 40)) + "' is out of the range of a double");
  if (error != std::errc() || end != token.data() + token.size())
    fail("expected a number for " + what + ", got '" + excerpt() + "'");
  return value;
}

std::int64_t MshText::count(std::size_t i, const std::string& what, std::int64_t per_line) const {
  const std::int64_t n = integer(i, what);
  if (n < 0) fail(what + " is negative (" + std::to_string(n) + ")");
  if (n > linesLeft() * per_line)
    fail(what + " " + std::to_string(n) + " is more than the rest of the file can hold (" +
         std::to_string(linesLeft()) + " lines left; file truncated?)");
  return n;
}

}  // namespace softafford::detail
