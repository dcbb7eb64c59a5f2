#include "run_log_format.hpp"

#include <cmath>
#include <cstdio>

namespace softafford::core {
namespace {
const char* const kAxes[] = {"x", "y", "z"};

void appendNumber(std::string& out, double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), ",%.9g", x);
  out += buf;
}

/// A cell that is empty when there is no (finite) value.
void appendOptional(std::string& out, std::optional<double> x) {
  if (x && std::isfinite(*x)) {
    appendNumber(out, *x);
  } else {
    out += ",";
  }
}
}  // namespace

std::string logHeader(const Pipeline& p, const std::vector<std::string>& stages,
                      const std::vector<std::string>& controller_metrics) {
  std::string h = "step,t,loss";
  for (const auto& name : p.features.componentNames()) h += ",kappa_" + name;
  for (int i = 0; i < p.markerCount(); ++i)
    for (int k = 0; k < p.dimension; ++k) h += ",marker" + std::to_string(i) + "_" + kAxes[k];
  for (int i = 0; i < p.markerCount(); ++i) h += ",marker" + std::to_string(i) + "_valid";
  for (int c = 0; c < p.contactCount(); ++c)
    for (int k = 0; k < p.dimension; ++k) h += ",action" + std::to_string(c) + "_" + kAxes[k];
  h += ",max_strain,tracking_error";
  for (const auto& name : controller_metrics) h += ",controller." + name;
  for (std::size_t s = 0; s + 1 < stages.size(); ++s) h += ",time_" + stages[s] + "_ms";
  return h;
}

std::string formatLogRow(const LogRow& row, const StageTimings& timings, int timed_stages) {
  std::string out = std::to_string(row.step);
  appendNumber(out, row.t);
  appendNumber(out, row.loss);
  for (Index i = 0; i < row.kappa.size(); ++i) appendNumber(out, row.kappa[i]);
  for (Index i = 0; i < row.markers.size(); ++i) appendNumber(out, row.markers[i]);
  for (bool v : row.valid) out += v ? ",1" : ",0";
  for (Index i = 0; i < row.action.size(); ++i) appendNumber(out, row.action[i]);
  appendOptional(out, row.max_strain);
  appendOptional(out, row.tracking_error);
  for (double x : row.controller_metrics) appendOptional(out, x);
  for (int s = 0; s < timed_stages; ++s) appendNumber(out, timings.last(s));
  return out;
}

}  // namespace softafford::core
