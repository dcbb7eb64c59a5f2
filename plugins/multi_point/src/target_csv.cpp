#include "target_csv.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "softafford/config_error.hpp"

namespace softafford::multi_point {
namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based column of the field's first non-space character
};

std::vector<Field> splitFields(const std::string& line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t first = start, last = end;
    while (first < last && std::isspace(static_cast<unsigned char>(line[first]))) ++first;
    while (last > first && std::isspace(static_cast<unsigned char>(line[last - 1]))) --last;
    fields.push_back({line.substr(first, last - first), static_cast<int>(first) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

class CsvErrors {
 public:
  CsvErrors(const std::string& path, const Value& key, const std::string& plugin)
      : path_(path), key_path_(key.path().empty() ? "target_file" : key.path()), plugin_(plugin) {}

  ConfigError at(int line, int column, const std::string& message) const {
    return ConfigError(
        Diagnostic{SourceLocation{path_, line, column}, key_path_, plugin_, message});
  }

 private:
  std::string path_, key_path_, plugin_;
};

bool parseInt(const std::string& text, int& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || v < -1000000000L || v > 1000000000L) return false;
  out = static_cast<int>(v);
  return true;
}

bool parseReal(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

}  // namespace

std::vector<TargetRow> readTargetCsv(const std::string& path, const Value& key,
                                     const std::string& plugin) {
  const CsvErrors errors(path, key, plugin);
  std::ifstream in(path);
  if (!in) {
    throw key.error("cannot read target file '" + path + "'", plugin);
  }
  std::vector<TargetRow> rows;
  std::string line;
  int line_number = 0;
  std::size_t field_count = 0;
  int first_row_line = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t content = line.find_first_not_of(" \t");
    if (content == std::string::npos || line[content] == '#') continue;
    const std::vector<Field> fields = splitFields(line);
    std::string first = fields[0].text;
    for (char& c : first) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (header_allowed && first == "marker") {
      header_allowed = false;
      if (fields.size() != 3 && fields.size() != 4) {
        throw errors.at(line_number, 1,
                        "header has " + std::to_string(fields.size()) +
                            " fields; expected marker,x,y (2D) or marker,x,y,z (3D)");
      }
      field_count = fields.size();
      first_row_line = line_number;
      continue;
    }
    header_allowed = false;
    if (field_count == 0) {
      if (fields.size() != 3 && fields.size() != 4) {
        throw errors.at(line_number, 1,
                        "row has " + std::to_string(fields.size()) +
                            " fields; expected marker,x,y (2D) or marker,x,y,z (3D)");
      }
      field_count = fields.size();
      first_row_line = line_number;
    } else if (fields.size() != field_count) {
      throw errors.at(line_number, 1,
                      "row has " + std::to_string(fields.size()) + " fields, but line " +
                          std::to_string(first_row_line) + " has " + std::to_string(field_count));
    }
    TargetRow row;
    row.line = line_number;
    if (!parseInt(fields[0].text, row.marker) || row.marker < 0) {
      throw errors.at(line_number, fields[0].column,
                      "marker must be a non-negative integer (a position in the pipeline's "
                      "`markers:` list), got '" +
                          fields[0].text + "'");
    }
    for (std::size_t k = 1; k < fields.size(); ++k) {
      double x = 0.0;
      if (!parseReal(fields[k].text, x) || !std::isfinite(x)) {
        throw errors.at(line_number, fields[k].column,
                        "coordinate " + std::to_string(k) + " must be a finite number (m), got '" +
                            fields[k].text + "'");
      }
      row.coordinates.push_back(x);
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) {
    throw errors.at(0, 0, "no target rows (expected one row marker,x,y(,z) per marker)");
  }
  return rows;
}

Vector targetsInMarkerOrder(const std::vector<TargetRow>& rows, const std::vector<int>& markers,
                            int dimension, const std::string& path, const Value& key,
                            const std::string& plugin) {
  const CsvErrors errors(path, key, plugin);
  std::map<int, int> slot;  // marker -> position in `markers`
  for (std::size_t i = 0; i < markers.size(); ++i) slot[markers[i]] = static_cast<int>(i);
  Vector targets(static_cast<Index>(dimension) * static_cast<Index>(markers.size()));
  std::map<int, int> seen_at;  // marker -> line
  for (const TargetRow& row : rows) {
    if (static_cast<int>(row.coordinates.size()) != dimension) {
      throw errors.at(row.line, 1,
                      "row has " + std::to_string(row.coordinates.size()) +
                          " coordinates, but the pipeline is " + std::to_string(dimension) + "D");
    }
    const auto it = slot.find(row.marker);
    if (it == slot.end()) {
      std::string list;
      for (int m : markers) list += (list.empty() ? "" : ", ") + std::to_string(m);
      throw errors.at(row.line, 1,
                      "marker " + std::to_string(row.marker) +
                          " is not one of the feature's markers [" + list + "]");
    }
    const auto [previous, inserted] = seen_at.emplace(row.marker, row.line);
    if (!inserted) {
      throw errors.at(row.line, 1,
                      "marker " + std::to_string(row.marker) + " already has a row (line " +
                          std::to_string(previous->second) + ")");
    }
    for (int k = 0; k < dimension; ++k) targets[dimension * it->second + k] = row.coordinates[k];
  }
  for (int m : markers) {
    if (!seen_at.count(m)) {
      throw errors.at(0, 0, "marker " + std::to_string(m) + " has no row");
    }
  }
  return targets;
}

}  // namespace softafford::multi_point
