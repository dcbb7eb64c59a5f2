// core::compareStaticResponse (PD-vs-FEM comparison, paper Fig. 6a): the NMSE definition on
// a model with scripted displacements, identical models, models that differ, bad input, and
// the nmse.csv file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "fem_model.hpp"
#include "fem_test_util.hpp"
#include "model_comparison.hpp"
#include "state_holding_model.hpp"

namespace softafford::fem {
namespace {

using core::compareStaticResponse;
using core::ModelComparison;

// A model whose static solution is a given displacement field (to check the arithmetic).
class ScriptedModel : public test_support::StateHoldingModel {
 public:
  ScriptedModel(Mesh mesh, NodeList fixed, Vector displacement)
      : StateHoldingModel(std::move(mesh), std::move(fixed), 0.01), u_(std::move(displacement)) {}
  SolveReport step(const Vector& a) override { return solveStatic(a); }
  SolveReport solveStatic(const Vector&) override {
    q_ = mesh_.rest + u_;
    return {};
  }
  SolveReport jacobian(JacobianMode, Matrix& J) override {
    J.resize(0, 0);
    return {};
  }
  SolveReport vectorJacobianProduct(JacobianMode, const Vector&, Vector& out) override {
    out.resize(0);
    return {};
  }
  void strain(StrainMeasure, Vector& s, SparseMatrix*) const override { s.resize(0); }
  double totalStrainEnergy() const override { return 0.0; }

 private:
  Vector u_;
};

TEST(ModelComparison, NmseIsNormalisedByTheMeanSquaredReferenceDisplacement) {
  const Mesh mesh = testing::rectangle(1.0, 1.0, 1, 1);  // 4 nodes
  // Reference: node 0 fixed, nodes 1..3 move by |u| = 1, 2, 2 -> ubar^2 = (1 + 4 + 4) / 3 = 3.
  const Vector u_ref = (Vector(8) << 0, 0, 1, 0, 0, 2, 2, 0).finished();
  const Vector u_mod = (Vector(8) << 0, 0, 1, 0.3, 0, 2, 2, -0.6).finished();
  ScriptedModel reference(mesh, {0}, u_ref), model(mesh, {0}, u_mod);
  const ModelComparison c = compareStaticResponse(model, reference, {3}, Vector2(2, 0));
  EXPECT_TRUE(c.converged());
  EXPECT_DOUBLE_EQ(c.normaliser, 3.0);
  EXPECT_DOUBLE_EQ(c.nmse(0), 0.0);
  EXPECT_DOUBLE_EQ(c.nmse(1), 0.09 / 3.0);
  EXPECT_DOUBLE_EQ(c.nmse(2), 0.0);
  EXPECT_DOUBLE_EQ(c.nmse(3), 0.36 / 3.0);
  EXPECT_DOUBLE_EQ(c.nmse_mean, (0.09 + 0.36) / 9.0);  // = sum |du|^2 / sum |u_ref|^2
  EXPECT_DOUBLE_EQ(c.nmse_max, 0.12);
  EXPECT_EQ(c.nmse_max_node, 3);
  EXPECT_DOUBLE_EQ(c.relative_l2, std::sqrt(0.05));
  EXPECT_DOUBLE_EQ(c.max_displacement_reference, 2.0);
  EXPECT_EQ(c.fixed[0], 1);
}

std::unique_ptr<FemModel> liverLikeBlock(MaterialLaw law, double poisson) {
  FemSettings s;
  s.elastic.law = law;
  s.elastic.youngs_modulus = 3000.0;
  s.elastic.poisson_ratio = poisson;
  s.elastic.density = 1000.0;
  const Mesh mesh = testing::boxOfTets(0.1, 0.06, 0.04, 5, 3, 2);
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i + 2) < 1e-12) s.fixed.push_back(i);  // base fixed
  return std::make_unique<FemModel>(mesh, s);
}

TEST(ModelComparison, IdenticalModelsAgreeExactly) {
  auto a = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  auto b = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  const int top = a->nodeCount() - 1;
  const ModelComparison c = compareStaticResponse(*a, *b, {top}, Vector3(0.01, 0, 0));
  ASSERT_TRUE(c.converged());
  EXPECT_EQ(c.nmse_max, 0.0);
  EXPECT_NEAR(c.max_displacement_reference, 0.01, 1e-15);  // the contact's own displacement
}

TEST(ModelComparison, SmallDisplacementsMakeTheLawsAgreeLargeOnesDoNot) {
  auto linear = liverLikeBlock(MaterialLaw::Linear, 0.3);
  auto neo = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  const int top = linear->nodeCount() - 1;
  const ModelComparison small = compareStaticResponse(*linear, *neo, {top}, Vector3(1e-4, 0, 0));
  const ModelComparison large = compareStaticResponse(*linear, *neo, {top}, Vector3(0.02, 0, 0));
  ASSERT_TRUE(small.converged() && large.converged());
  std::printf("linear vs neo-Hookean: nmse_mean %.3e (0.1 mm), %.3e (20 mm)\n", small.nmse_mean,
              large.nmse_mean);
  EXPECT_LT(small.nmse_mean, 1e-5);  // differences O(strain): 1e-3 -> NMSE ~1e-6
  EXPECT_GT(large.nmse_mean, 10 * small.nmse_mean);
  // A different Poisson ratio changes the displacement field, at any amplitude.
  auto other = liverLikeBlock(MaterialLaw::NeoHookean, 0.45);
  const ModelComparison nu = compareStaticResponse(*other, *neo, {top}, Vector3(1e-4, 0, 0));
  EXPECT_GT(nu.nmse_mean, 100 * small.nmse_mean);
}

TEST(ModelComparison, MismatchedModelsAndInputsAreRejected) {
  auto a = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  FemSettings s;
  FemModel other_mesh(testing::boxOfTets(0.1, 0.06, 0.04, 5, 3, 3), s);
  EXPECT_THROW(compareStaticResponse(*a, other_mesh, {1}, Vector3(0.01, 0, 0)),
               std::invalid_argument);
  s.fixed = {0};
  FemModel other_fixed(testing::boxOfTets(0.1, 0.06, 0.04, 5, 3, 2), s);
  EXPECT_THROW(compareStaticResponse(*a, other_fixed, {1}, Vector3(0.01, 0, 0)),
               std::invalid_argument);
  auto b = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  const int top = a->nodeCount() - 1;
  EXPECT_THROW(compareStaticResponse(*a, *b, {top}, Vector2(0.01, 0)), std::invalid_argument);
  EXPECT_THROW(compareStaticResponse(*a, *b, {top}, Vector3(0, 0, 0)), std::invalid_argument);
}

TEST(ModelComparison, WritesOneCsvRowPerNode) {
  auto a = liverLikeBlock(MaterialLaw::Corotational, 0.3);
  auto b = liverLikeBlock(MaterialLaw::NeoHookean, 0.3);
  const int top = a->nodeCount() - 1;
  const ModelComparison c = compareStaticResponse(*a, *b, {top}, Vector3(0.01, 0.0, 0.0));
  const std::string path = ::testing::TempDir() + "fem_nmse.csv";
  core::writeNmseCsv(c, b->mesh(), path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "node,x,y,z,fixed,contact,u_model,u_reference,error,nmse");
  int rows = 0;
  double nmse_sum = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 10u);
    if (cells[4] == "0") nmse_sum += std::stod(cells[9]);
    ++rows;
  }
  EXPECT_EQ(rows, a->nodeCount());
  int moving = 0;
  for (char f : c.fixed) moving += f ? 0 : 1;
  EXPECT_NEAR(nmse_sum / moving, c.nmse_mean, 1e-6 * c.nmse_mean + 1e-12);
  EXPECT_THROW(core::writeNmseCsv(c, b->mesh(), "/nonexistent-dir/x.csv"), RuntimeFault);
}

}  // namespace
}  // namespace softafford::fem
