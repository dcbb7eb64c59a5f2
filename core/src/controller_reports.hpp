// What a controller reports besides its action (controller.hpp): its one-step prediction of
// the features (predictedFeatures(), scored as log.csv's `tracking_error`) and its per-step
// named figures (metricNames()/lastMetrics(), log.csv's `controller.NAME` columns), checked
// every step and summarised for summary.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "softafford/controller.hpp"

namespace softafford::core {

/// Statistics of one figure over the logged steps where it is finite.
struct FigureStats {
  int count = 0;
  double sum = 0.0;
  double max = 0.0;  ///< meaningful when count > 0
  void add(double x);
  std::optional<double> mean() const;
};

class ControllerReports {
 public:
  /// Reads `controller`'s metricNames() (after its reset()). `name` is the controller's
  /// plugin name for messages; `feature_count` the o of a valid prediction. Throws
  /// RuntimeFault for a name that is empty, repeated, or holds a character that would break
  /// log.csv's header (',', '"', whitespace).
  ControllerReports(const Controller& controller, std::string name, int feature_count);

  const std::vector<std::string>& metricNames() const { return names_; }

  /// The tracking error of the prediction made at the previous control step against `kappa`,
  /// this step's measurement: |kappa - predicted| (Euclidean); nullopt without a prediction
  /// (the first step, or a controller that predicted nothing). Consumes the prediction.
  std::optional<double> track(const Vector& kappa);
  /// After computeAction(): keeps the controller's prediction for the next track() and its
  /// metrics for this step's row. Throws RuntimeFault naming the controller for a prediction
  /// that is neither empty nor of o finite entries, or metrics not one per metricNames().
  void collect(const Controller& controller);
  /// This step's metrics (one per metricNames(); NaN: not measured).
  const std::vector<double>& metrics() const { return metrics_; }

  /// Counts a logged row's tracking error and metrics into the run's statistics.
  void record(std::optional<double> tracking_error);
  const FigureStats& trackingStats() const { return tracking_; }
  const std::vector<FigureStats>& metricStats() const { return metric_stats_; }

 private:
  std::string name_;
  int feature_count_;
  std::vector<std::string> names_;
  std::optional<Vector> prediction_;
  std::vector<double> metrics_;
  FigureStats tracking_;
  std::vector<FigureStats> metric_stats_;
};

}  // namespace softafford::core
