// ControllerReports on its own: which prediction a measurement is scored against, the
// statistics over finite values, and the checks of names and sizes (RuntimeFault naming the
// controller, never a crash).
#include "controller_reports.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace softafford::core {
namespace {

class Reporting final : public Controller {
 public:
  bool requiresModel() const override { return false; }
  Vector computeAction(const ControlInput&) override { return {}; }
  Vector predictedFeatures() const override { return prediction; }
  std::vector<std::string> metricNames() const override { return names; }
  std::vector<double> lastMetrics() const override { return metrics; }
  Vector prediction;
  std::vector<std::string> names;
  std::vector<double> metrics;
};

std::string faultOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const RuntimeFault& e) {
    return e.what();
  }
  return "no fault";
}

TEST(ControllerReportsUnit, EachMeasurementIsScoredAgainstThePreviousStepsPrediction) {
  Reporting c;
  ControllerReports reports(c, "demo", 2);
  EXPECT_FALSE(reports.track(Vector::Zero(2)));  // step 0: nothing predicted yet
  c.prediction = Vector::Constant(2, 1.0);
  reports.collect(c);
  const auto e = reports.track(Vector::Constant(2, 4.0));  // |(3, 3)| = 3 sqrt(2)
  ASSERT_TRUE(e);
  EXPECT_DOUBLE_EQ(*e, 3.0 * std::sqrt(2.0));
  EXPECT_FALSE(reports.track(Vector::Constant(2, 4.0)));  // consumed
  c.prediction = Vector();                                // a step without a prediction leaves none
  reports.collect(c);
  EXPECT_FALSE(reports.track(Vector::Zero(2)));
  reports.record(3.0);
  reports.record(std::nullopt);
  reports.record(1.0);
  EXPECT_EQ(reports.trackingStats().count, 2);
  EXPECT_DOUBLE_EQ(*reports.trackingStats().mean(), 2.0);
  EXPECT_DOUBLE_EQ(reports.trackingStats().max, 3.0);
}

TEST(ControllerReportsUnit, MetricStatisticsSkipNaN) {
  Reporting c;
  c.names = {"a", "b"};
  ControllerReports reports(c, "demo", 1);
  for (double x : {2.0, std::nan(""), -1.0}) {
    c.metrics = {x, NAN};
    reports.collect(c);
    reports.record(std::nullopt);
  }
  EXPECT_EQ(reports.metricStats()[0].count, 2);
  EXPECT_DOUBLE_EQ(reports.metricStats()[0].sum, 1.0);
  EXPECT_DOUBLE_EQ(reports.metricStats()[0].max, 2.0);
  EXPECT_DOUBLE_EQ(*reports.metricStats()[0].mean(), 0.5);
  EXPECT_FALSE(reports.metricStats()[1].mean());  // never measured: null in summary.json
}

TEST(ControllerReportsUnit, BadNamesAndSizesAreFaultsNamingTheController) {
  Reporting c;
  c.names = {"solve ms"};
  EXPECT_EQ(faultOf([&] { ControllerReports(c, "demo", 1); }),
            "controller 'demo': metric name 'solve ms' is not usable as a log.csv column "
            "(non-empty, no ',', '\"' or whitespace)");
  c.names = {"x", "x"};
  EXPECT_EQ(faultOf([&] { ControllerReports(c, "demo", 1); }),
            "controller 'demo': metric name 'x' is given twice by metricNames()");
  c.names = {"x"};
  ControllerReports reports(c, "demo", 2);
  c.metrics = {1.0};
  c.prediction = Vector::Constant(3, 0.0);
  EXPECT_EQ(faultOf([&] { reports.collect(c); }),
            "controller 'demo': predictedFeatures() has 3 entries, expected 2 (one per feature "
            "component) or none");
  c.prediction = Vector::Constant(2, NAN);
  EXPECT_EQ(faultOf([&] { reports.collect(c); }),
            "controller 'demo': predictedFeatures() is not finite");
  c.prediction = Vector();
  c.metrics = {};
  EXPECT_EQ(faultOf([&] { reports.collect(c); }),
            "controller 'demo': lastMetrics() has 0 values, expected 1 (one per metricNames() "
            "entry)");
}

}  // namespace
}  // namespace softafford::core
