// Target marker positions from a CSV file, for `multi_point`'s `target_file`.
//
// Format (UTF-8/ASCII text, comma separated, spaces around fields ignored, CRLF accepted):
//   # lines starting with '#' and blank lines are ignored
//   marker,x,y,z            <- optional header: first field "marker" (any case)
//   0,0.0100,0.0200,0.0000  <- one row per marker: the pipeline-marker position (the same
//   3,0.0450,0.0615,0.0020     index as in `markers:`), then its d target coordinates, m,
//                              world frame
// Every marker of the feature has exactly one row; rows for other markers are an error.
// 2D files have three fields per row (marker,x,y), 3D files four.
#pragma once

#include <string>
#include <vector>

#include "softafford/types.hpp"
#include "softafford/value.hpp"

namespace softafford::multi_point {

struct TargetRow {
  int marker = 0;
  std::vector<double> coordinates;  // d values, m
  int line = 0;                     // 1-based line in the file
};

/// Reads the rows of `path`. Throws ConfigError at FILE:LINE:COL for an unreadable file, a
/// non-integer marker, a non-numeric or non-finite coordinate, rows of different lengths, or
/// an empty file; `key` (the `target_file` value) gives the key path and `plugin` the name.
std::vector<TargetRow> readTargetCsv(const std::string& path, const Value& key,
                                     const std::string& plugin);

/// Checks `rows` against the feature's markers (d coordinates each, every marker once, no
/// others) and returns the targets stacked in the order of `markers` (d*k). Throws
/// ConfigError at the offending line (or at the file for a missing marker).
Vector targetsInMarkerOrder(const std::vector<TargetRow>& rows, const std::vector<int>& markers,
                            int dimension, const std::string& path, const Value& key,
                            const std::string& plugin);

}  // namespace softafford::multi_point
