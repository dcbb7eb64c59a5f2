#include "controller_reports.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace softafford::core {

void FigureStats::add(double x) {
  if (!std::isfinite(x)) return;
  max = count == 0 ? x : std::max(max, x);
  sum += x;
  ++count;
}

std::optional<double> FigureStats::mean() const {
  if (count == 0) return std::nullopt;
  return sum / count;
}

ControllerReports::ControllerReports(const Controller& controller, std::string name,
                                     int feature_count)
    : name_(std::move(name)), feature_count_(feature_count), names_(controller.metricNames()) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const std::string& metric = names_[i];
    const bool bad_char = std::any_of(metric.begin(), metric.end(), [](char c) {
      return c == ',' || c == '"' || std::isspace(static_cast<unsigned char>(c));
    });
    if (metric.empty() || bad_char)
      throw RuntimeFault("controller '" + name_ + "': metric name '" + metric +
                         "' is not usable as a log.csv column (non-empty, no ',', '\"' or "
                         "whitespace)");
    if (std::find(names_.begin(), names_.begin() + i, metric) != names_.begin() + i)
      throw RuntimeFault("controller '" + name_ + "': metric name '" + metric +
                         "' is given twice by metricNames()");
  }
  metrics_.assign(names_.size(), std::numeric_limits<double>::quiet_NaN());
  metric_stats_.resize(names_.size());
}

std::optional<double> ControllerReports::track(const Vector& kappa) {
  std::optional<Vector> prediction = std::move(prediction_);
  prediction_.reset();
  if (!prediction || prediction->size() != kappa.size()) return std::nullopt;
  return (kappa - *prediction).norm();
}

void ControllerReports::collect(const Controller& controller) {
  Vector prediction = controller.predictedFeatures();
  if (prediction.size() != 0) {
    if (prediction.size() != feature_count_)
      throw RuntimeFault("controller '" + name_ + "': predictedFeatures() has " +
                         std::to_string(prediction.size()) + " entries, expected " +
                         std::to_string(feature_count_) + " (one per feature component) or none");
    if (!prediction.allFinite())
      throw RuntimeFault("controller '" + name_ + "': predictedFeatures() is not finite");
    prediction_ = std::move(prediction);
  }
  std::vector<double> metrics = controller.lastMetrics();
  if (metrics.size() != names_.size())
    throw RuntimeFault("controller '" + name_ + "': lastMetrics() has " +
                       std::to_string(metrics.size()) + " values, expected " +
                       std::to_string(names_.size()) + " (one per metricNames() entry)");
  metrics_ = std::move(metrics);
}

void ControllerReports::record(std::optional<double> tracking_error) {
  if (tracking_error) tracking_.add(*tracking_error);
  for (std::size_t i = 0; i < metrics_.size(); ++i) metric_stats_[i].add(metrics_[i]);
}

}  // namespace softafford::core
