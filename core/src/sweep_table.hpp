// DIR/sweep.csv of `softafford sweep`: one row per combination run, appended as each run
// ends, so that an interrupted sweep resumes where it stopped.
//   contacts,affordance,converged,steps,final_total_strain
//   55 98,3.1e-08,1,212,2.4e-06
// contacts: model nodes separated by spaces; converged 1/0; final_total_strain in m^2 (2D)
// or m^3 (3D), empty when the run did not report it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace softafford::core {

struct SweepRow {
  std::string contacts;
  double affordance = 0.0;
  bool converged = false;
  int steps = 0;
  std::optional<double> final_total_strain;
};

/// The rows of an existing sweep.csv (none if the file is absent). Throws RuntimeFault on a
/// file that is not a sweep table (another header, a malformed row), naming its line.
std::vector<SweepRow> readSweepTable(const std::string& path);
/// Appends `row` (writing the header first if the file is new or empty) and flushes.
void appendSweepRow(const std::string& path, const SweepRow& row);

}  // namespace softafford::core
