#include "sweep_table.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "softafford/config_error.hpp"

namespace softafford::core {
namespace {

constexpr const char* kHeader = "contacts,affordance,converged,steps,final_total_strain";

}  // namespace

std::vector<SweepRow> readSweepTable(const std::string& path) {
  std::vector<SweepRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader)
        throw RuntimeFault(path + ":1: not a sweep table (expected the header " +
                           std::string(kHeader) + ")");
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) f.push_back(field);
    if (line.back() == ',') f.emplace_back();
    try {
      if (f.size() != 5) throw std::invalid_argument("fields");
      SweepRow row;
      row.contacts = f[0];
      row.affordance = std::stod(f[1]);
      row.converged = f[2] == "1";
      row.steps = std::stoi(f[3]);
      if (!f[4].empty()) row.final_total_strain = std::stod(f[4]);
      rows.push_back(row);
    } catch (const std::exception&) {
      throw RuntimeFault(path + ":" + std::to_string(number) + ": malformed sweep row (expected " +
                         kHeader + ")");
    }
  }
  return rows;
}

void appendSweepRow(const std::string& path, const SweepRow& row) {
  const bool fresh = !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  std::ofstream out(path, std::ios::app);
  out.precision(12);
  if (fresh) out << kHeader << "\n";
  out << row.contacts << "," << row.affordance << "," << (row.converged ? 1 : 0) << "," << row.steps
      << ",";
  if (row.final_total_strain) out << *row.final_total_strain;
  out << "\n";
  out.flush();
  if (!out) throw RuntimeFault("cannot write " + path);
}

}  // namespace softafford::core
