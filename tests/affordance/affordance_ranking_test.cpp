// The affordance ranking in process: the distance filter, the exact Jacobians from the
// model's Green's functions against direct solves, and a ranking whose best pair is known by
// symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "candidate_jacobians.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"

namespace softafford {
namespace {

std::string config(const std::string& name) {
  return std::string(AFFORDANCE_CONFIG_DIR) + "/" + name;
}

std::unique_ptr<core::Pipeline> build(const std::string& name,
                                      const std::vector<std::string>& overrides = {}) {
  static core::RunLogger logger;
  static core::PluginRegistry registry({TEST_PLUGIN_DIR, PLUGIN_DIR}, logger);
  return core::buildPipeline(core::loadPipelineConfig(config(name), overrides, registry), registry);
}

double relativeDifference(const Matrix& a, const Matrix& b) {
  return (a - b).norm() / b.norm();
}

TEST(AffordanceCombinations, BinomialCounts) {
  EXPECT_EQ(core::binomial(27, 2), 351);
  EXPECT_EQ(core::binomial(60, 3), 34220);
  EXPECT_EQ(core::binomial(5, 6), 0);
  EXPECT_EQ(core::binomial(200, 100), 1LL << 62);  // saturates
}

TEST(AffordanceCombinations, DistanceFilterOnTheAuthorsCandidates) {
  auto p = build("ranking_27.yaml");
  const auto& candidates = p->affordance_plan->candidates;
  ASSERT_EQ(candidates.size(), 27u);
  long long skipped = -1;
  // No filter: all C(27, 2).
  EXPECT_EQ(core::contactCombinations(candidates, 2, 0.0, &skipped).size(), 351u);
  EXPECT_EQ(skipped, 0);
  // 0.0101 m removes the 8 neighbour pairs 0.01 m apart on each of the three edges.
  EXPECT_EQ(core::contactCombinations(candidates, 2, 0.0101, &skipped).size(), 351u - 24u);
  EXPECT_EQ(skipped, 24);
  // 0.02 m (the paper's) also removes the two corner pairs 0.0141 m apart: (99, 111) and
  // (109, 119); pairs exactly 0.02 m apart stay.
  const auto kept = core::contactCombinations(candidates, 2, 0.02, &skipped);
  EXPECT_EQ(kept.size(), 351u - 26u);
  EXPECT_EQ(skipped, 26);
  double closest = 1.0;
  for (const auto& c : kept)
    closest = std::min(closest, (candidates[c[0]].position - candidates[c[1]].position).norm());
  EXPECT_NEAR(closest, 0.02, 1e-12);
  // Triples: every pair of each kept triple passes.
  for (const auto& c : core::contactCombinations(candidates, 3, 0.02, nullptr))
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        ASSERT_GE((candidates[c[a]].position - candidates[c[b]].position).norm(), 0.02 - 1e-12);
}

TEST(AffordanceCandidates, HalfBallsPointOutwardWithTheirInwardBall) {
  auto p = build("ranking_27.yaml");
  const auto& candidates = p->affordance_plan->candidates;
  // Node 55 (left edge): outward -x, so the half-space normal is +x; node 115 (top): +y.
  const ActionSet& left = candidates[4].action_set;
  ASSERT_EQ(candidates[4].node, 55);
  ASSERT_EQ(left.halfspace_normals.size(), 1u);
  EXPECT_NEAR(left.halfspace_normals[0](0), 1.0, 1e-12);
  EXPECT_NEAR(left.halfspace_normals[0](1), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(left.radius, 2.0e-4);
  EXPECT_DOUBLE_EQ(left.inward_radius, 5.0e-5);
  Vector out(2), in_small(2), in_large(2);
  out << -1.9e-4, 0.5e-5;
  in_small << 4.0e-5, 0.0;
  in_large << 6.0e-5, 0.0;
  EXPECT_TRUE(left.contains(out));
  EXPECT_TRUE(left.contains(in_small));
  EXPECT_FALSE(left.contains(in_large));
  const ActionSet& top = candidates[22].action_set;
  ASSERT_EQ(candidates[22].node, 115);
  EXPECT_NEAR(top.halfspace_normals[0](1), -1.0, 1e-12);
}

TEST(AffordanceCandidates, BoundaryNormalsOfTheSquare) {
  auto p = build("ranking_27.yaml");
  const core::MeshBoundary b = core::meshBoundary(p->model->mesh());
  EXPECT_EQ(b.nodes.size(), 40u);  // 4 * 11 - 4 corners counted once
  const std::map<int, std::pair<double, double>> expected = {
      {55, {-1, 0}}, {65, {1, 0}}, {115, {0, 1}}, {5, {0, -1}}, {120, {M_SQRT1_2, M_SQRT1_2}}};
  for (const auto& [node, n] : expected) {
    const auto at = std::find(b.nodes.begin(), b.nodes.end(), node);
    ASSERT_NE(at, b.nodes.end()) << node;
    const Vector& normal = b.normals[at - b.nodes.begin()];
    EXPECT_NEAR(normal(0), n.first, 1e-12) << node;
    EXPECT_NEAR(normal(1), n.second, 1e-12) << node;
  }
}

// The Green's-function route (one contactJacobians() with all 27 candidates held) against a
// setContacts(psi) + jacobian() per combination, in both linearisations. The model's
// Jacobian solves stop at a relative residual of 1e-8 (pd's default krylov tolerance).
TEST(CandidateJacobians, ExactFromGreensFunctionsMatchesDirectSolves) {
  for (const JacobianMode mode : {JacobianMode::Static, JacobianMode::Step}) {
    auto p = build("ranking_27.yaml");
    NodeList nodes;
    for (const core::Candidate& c : p->affordance_plan->candidates) nodes.push_back(c.node);
    core::CandidateJacobians greens(*p->model, nodes, mode, true);
    ASSERT_TRUE(greens.usesGreensFunctions());
    core::CandidateJacobians direct(*p->model, nodes, mode, false);
    ASSERT_FALSE(direct.usesGreensFunctions());
    const std::vector<std::vector<int>> combinations = {{4, 13},    {0, 26},    {8, 18},
                                                        {3, 4, 22}, {0, 9, 18}, {2, 11, 20, 25}};
    double worst = 0.0, smallest_gap = 1e9;
    for (const auto& combination : combinations) {
      const std::vector<Matrix> a = greens.held(combination), b = direct.held(combination);
      ASSERT_EQ(a.size(), combination.size());
      for (std::size_t j = 0; j < a.size(); ++j) {
        worst = std::max(worst, relativeDifference(a[j], b[j]));
        // Negative control: held together differs from held alone (superposition).
        smallest_gap =
            std::min(smallest_gap, relativeDifference(direct.single(combination[j]), b[j]));
      }
    }
    for (int k : {0, 4, 22, 26})
      worst = std::max(worst, relativeDifference(greens.single(k), direct.single(k)));
    // Measured 3.1e-8 (static), 8.6e-8 (step); bound 1e-6.
    EXPECT_LT(worst, 1e-6) << jacobianModeName(mode);
    // Measured 0.047 (static), 0.0024 (step); bound 1e-3.
    EXPECT_GT(smallest_gap, 1e-3) << jacobianModeName(mode);
    EXPECT_EQ(greens.modelSolves(), 1);
  }
}

// Every piece of symmetric.yaml is mirror-symmetric about y = x: so is the ranking. The
// best pair is a mirror pair {11 r + 10, 110 + r} (measured: 54 and 114, the markers'
// heights), and a combination and its mirror image score alike.
TEST(AffordanceRanking, BestPairOfASymmetricCaseIsAMirrorPair) {
  for (const std::string jacobian : {"superposition", "exact"}) {
    auto p = build("symmetric.yaml", {"affordance.jacobian=" + jacobian});
    ASSERT_TRUE(p->contact_choice);  // contacts: auto
    const core::AffordanceRanking& r = *p->contact_choice;
    ASSERT_EQ(r.ranked.size(), 152u);  // C(19, 2) = 171, 19 closer than 0.02 m
    auto mirror = [](int node) { return 11 * (node % 11) + node / 11; };
    const NodeList best = r.ranked.front().nodes;
    EXPECT_EQ(std::set<int>({mirror(best[0]), mirror(best[1])}),
              std::set<int>(best.begin(), best.end()))
        << jacobian;
    EXPECT_EQ(std::set<int>(best.begin(), best.end()), std::set<int>({54, 114})) << jacobian;
    EXPECT_EQ(p->contact_nodes, best) << jacobian;  // the run uses the best combination
    std::map<std::set<int>, double> score;
    for (const auto& c : r.ranked) score[{c.nodes[0], c.nodes[1]}] = c.score.score;
    double worst = 0.0;
    for (const auto& [nodes, s] : score) {
      const std::set<int> image = {mirror(*nodes.begin()), mirror(*nodes.rbegin())};
      ASSERT_TRUE(score.count(image));
      worst = std::max(worst, std::abs(score[image] - s) / s);
    }
    EXPECT_LT(worst, 1e-10) << jacobian;  // measured 1e-14 in both modes
    // Ranked best first.
    for (std::size_t k = 1; k < r.ranked.size(); ++k)
      ASSERT_GE(r.ranked[k - 1].score.score, r.ranked[k].score.score);
  }
}

}  // namespace
}  // namespace softafford
