// The `minkowski` plugin loaded by name: its score, area metric and per-contact terms on a
// hand-computed query; bad keys located in the snippet; through the CLI, bad keys exit 2
// with FILE:LINE:COL, `softafford plugins minkowski` lists the keys, and a run's affordance
// stage scores the configured contacts (twice the test metric's ball bound, analytic).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cli_runner.hpp"
#include "softafford/affordance_metric.hpp"
#include "softafford/config_error.hpp"
#include "softafford/testing/plugin_loader.hpp"

namespace softafford {
namespace {

using testing::PluginLoader;

AffordanceQuery diagonalQuery(double r) {
  AffordanceQuery q;
  q.dimension = 2;
  q.contact_nodes = {5, 9};
  Matrix J1 = Vector2(2.0, 3.0).asDiagonal(), J2 = Matrix::Identity(2, 2);
  q.marker_jacobians = {J1, J2};
  ActionSet ball;
  ball.radius = r;
  ActionSet half = ball;
  half.halfspace_normals = {Vector2(1.0, 0.0)};  // allowed x <= 0
  q.action_sets = {ball, half};
  q.dkappa_ds = Matrix::Identity(2, 2);
  q.kappa = Vector2(0.0, 0.0);
  q.kappa_target = Vector2(0.5, 1.0);
  q.weights = Vector2(2.0, 1.0);
  return q;
}

TEST(MinkowskiPlugin, ScoresAHandComputedQuery) {
  PluginLoader plugins;
  auto metric = plugins.create<AffordanceMetric>("plugin: minkowski\nvertices: 64");
  const double r = 0.002;
  const AffordanceScore s = metric->score(diagonalQuery(r));
  // g = -2 Q (kappa - kappa*) = (2, 2); contact 1: r |J1^T g| = r |(4, 6)|; contact 2: the
  // half-disk x <= 0 in direction (2, 2): the corner (0, r), value 2 r.
  ASSERT_EQ(s.per_contact.size(), 2u);
  EXPECT_NEAR(s.per_contact[0], r * std::hypot(4.0, 6.0), 1e-16);
  EXPECT_NEAR(s.per_contact[1], 2.0 * r, 1e-16);
  EXPECT_NEAR(s.score, s.per_contact[0] + s.per_contact[1], 1e-16);
  EXPECT_EQ(metric->unit(), "loss units");
  // Area: the 64-gon of radius r mapped by diag(2, 3) (+) the inscribed half-disk polygon;
  // the Minkowski sum's area exceeds the sum of the two areas (mixed area > 0).
  const double gon = 0.5 * 64 * r * r * std::sin(2.0 * std::numbers::pi / 64);
  EXPECT_GT(s.area_metric, 6.0 * gon + 0.5 * gon);
  EXPECT_LT(s.area_metric, std::numbers::pi * (3.0 + 1.0) * (3.0 + 1.0) * r * r);
  EXPECT_NE(s.detail.find("Y_min=1"), std::string::npos) << s.detail;

  auto polygon = plugins.create<AffordanceMetric>("plugin: minkowski\naffordance: polygon");
  const AffordanceScore p = polygon->score(diagonalQuery(r));
  EXPECT_LE(p.score, s.score);
  EXPECT_GT(p.score, 0.99 * s.score);  // K = 32 default
  auto no_area = plugins.create<AffordanceMetric>("plugin: minkowski\narea_metric: false");
  EXPECT_TRUE(std::isnan(no_area->score(diagonalQuery(r)).area_metric));
}

TEST(MinkowskiPlugin, MisfitQueryIsARuntimeFault) {
  PluginLoader plugins;
  auto metric = plugins.create<AffordanceMetric>("plugin: minkowski");
  AffordanceQuery q = diagonalQuery(0.001);
  q.action_sets.pop_back();
  EXPECT_THROW(metric->score(q), RuntimeFault);
}

std::string configErrorOf(const std::string& yaml) {
  PluginLoader plugins;
  try {
    plugins.create<AffordanceMetric>(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MinkowskiPlugin, BadKeysAreLocated) {
  EXPECT_NE(configErrorOf("plugin: minkowski\nvertices: 3").find("snippet.yaml:2:"),
            std::string::npos);
  EXPECT_NE(configErrorOf("plugin: minkowski\nvertices: 3").find("vertices"), std::string::npos);
  const std::string too_many = configErrorOf("plugin: minkowski\nvertices: 1000");
  EXPECT_NE(too_many.find("256"), std::string::npos) << too_many;
  const std::string choice = configErrorOf("plugin: minkowski\naffordance: exact");
  EXPECT_NE(choice.find("snippet.yaml:2:"), std::string::npos) << choice;
  EXPECT_NE(choice.find("support"), std::string::npos) << choice;
  const std::string unknown = configErrorOf("plugin: minkowski\nvertex: 8");
  EXPECT_NE(unknown.find("vertices"), std::string::npos) << unknown;  // did you mean
}

std::string toyConfig() {
  return std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml";
}

TEST(MinkowskiCli, BadKeyExitsTwoWithItsLocation) {
  const auto r = test::runCli({"validate", toyConfig(), "--plugin-path", TEST_PLUGIN_DIR, "--set",
                               "affordance={metric: {plugin: minkowski, vertices: 2}}"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: affordance.metric.vertices"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(":1:"), std::string::npos) << r.err;  // FILE:LINE:COL of the --set
}

TEST(MinkowskiCli, PluginsListsTheKeys) {
  const auto r = test::runCli({"plugins", "minkowski"});
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* key : {"vertices", "affordance", "area_metric", "support", "polygon"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
}

TEST(MinkowskiCli, RunScoresTheConfiguredContacts) {
  // The toy run of tests/runtime (run_loop_test AffordanceStageScoresTheConfiguredContacts):
  // balls of radius 0.001 m, identity features, Q = 1: Delta L_m = 2 x the test metric's
  // sum_j r |J_j^T (k - k*)|, whose analytic value is 0.001 * 0.004 * (c0 + c1).
  const std::string dir = test::freshDir("minkowski_run");
  const auto r =
      test::runCli({"run", toyConfig(), "--out", dir, "--plugin-path", TEST_PLUGIN_DIR, "--set",
                    "affordance={metric: {plugin: minkowski}}", "--set", "max_steps=1"});
  EXPECT_EQ(r.status, 1) << r.err;  // stopped by max_steps before the task is done
  const YAML::Node summary = test::readJson(dir + "/summary.json");
  ASSERT_TRUE(summary["affordance"]) << r.err;
  auto w = [](double dx, double dy) { return std::exp(-(dx * dx + dy * dy) / (0.05 * 0.05)); };
  const double c0 = w(0.0, -0.025) + w(0.0, 0.025), c1 = w(-0.05, -0.025) + w(-0.05, 0.025);
  EXPECT_NEAR(summary["affordance"]["score"].as<double>(), 2.0 * 0.001 * 0.004 * (c0 + c1), 1e-12);
  EXPECT_EQ(summary["affordance"]["unit"].as<std::string>(), "loss units");
}

}  // namespace
}  // namespace softafford
