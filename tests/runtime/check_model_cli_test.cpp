// `softafford check-model` on pipelines as configured (no override): the verdict and the
// figures of check.json, on the shipped pipelines, on a user's Gmsh tet mesh with the pd
// defaults, and on a toy model whose Jacobian is wrong on purpose (it must FAIL).
//
// Bounds: each figure is asserted near its measured value (the measurement is in the
// comment, the margin stated); the verdict bounds themselves come from check.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cli_runner.hpp"

namespace softafford {
namespace {

namespace fs = std::filesystem;

struct Checked {
  test::CliResult cli;
  YAML::Node json;
};

Checked checkModel(const std::string& config, std::vector<std::string> extra = {},
                   int timeout_s = 240) {
  const std::string out = test::freshDir("check");
  std::vector<std::string> args = {"check-model", config, "--out", out};
  args.insert(args.end(), extra.begin(), extra.end());
  Checked c;
  c.cli = test::runCli(args, timeout_s);
  if (fs::exists(out + "/check.json")) c.json = test::readJson(out + "/check.json");
  return c;
}

double number(const YAML::Node& node) {
  return node.as<double>();
}

/// The figures every pd pipeline must show: a converging Newton reference, the verdict on
/// both modes within its bounds, and the bounds those of the pipeline's jacobian tolerance.
void expectPassedWithConvergedReference(const Checked& c, double jacobian_tolerance) {
  ASSERT_EQ(c.cli.status, 0) << c.cli.out << c.cli.err;
  ASSERT_TRUE(c.json.IsMap()) << c.cli.out;
  EXPECT_EQ(c.json["verdict"].as<std::string>(), "passed");
  const YAML::Node reference = c.json["reference"];
  EXPECT_NE(reference["forward_solver"].as<std::string>().find("newton"), std::string::npos);
  EXPECT_TRUE(reference["converged"].as<bool>());
  const double h = number(c.json["fd_step"]);
  EXPECT_NEAR(number(reference["tolerance_m"]), 1e-6 * h, 1e-9 * h);
  for (const char* mode : {"step", "static"}) {
    const YAML::Node m = c.json["modes"][mode];
    EXPECT_TRUE(m["passed"].as<bool>()) << mode;
    EXPECT_TRUE(m["reference_forward"]["converged"].as<bool>()) << mode;
    EXPECT_DOUBLE_EQ(number(m["jacobian"]["tolerance"]), jacobian_tolerance) << mode;
    EXPECT_DOUBLE_EQ(number(m["jacobian_bound"]), std::max(1e-5, 100 * jacobian_tolerance));
    EXPECT_DOUBLE_EQ(number(m["vjp_bound"]), std::max(1e-12, 100 * jacobian_tolerance));
  }
}

/// The step mode's gap between the pipeline's own (unconverged) solve and the converged map,
/// within a factor 2 either way of the measured `node_gap` (m) and `derivative_gap`.
void expectStepGapNear(const Checked& c, double node_gap, double derivative_gap) {
  ASSERT_TRUE(c.json["pipeline_vs_converged"]["step"].IsMap()) << c.cli.out;
  const YAML::Node gap = c.json["pipeline_vs_converged"]["step"];
  EXPECT_GT(number(gap["max_node_gap_m"]), 0.5 * node_gap);
  EXPECT_LT(number(gap["max_node_gap_m"]), 2.0 * node_gap);
  EXPECT_GT(number(gap["map_derivative_gap"]), 0.5 * derivative_gap);
  EXPECT_LT(number(gap["map_derivative_gap"]), 2.0 * derivative_gap);
  EXPECT_FALSE(c.json["pipeline_vs_converged"]["static"].IsDefined());  // Newton converges
}

// configs/paper/pretension_jt.yaml: 121 nodes, 2 contacts, step = the authors' 10
// local/global iterations as a fixed budget. Measured: J vs FD step 1.40e-8, static 6.1e-9;
// VJP 3.1e-9 (bounds ~7-10x above); the fixed-budget step is 1.09e-5 m from the converged one
// (relative 9.4e-2), the derivative of its map 0.133 from the converged map's (bounds: a
// factor 2 either way).
TEST(CheckModelCli, PretensionAsConfigured) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/pretension_jt.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_NEAR(number(c.json["fd_step"]), 1e-5 * std::sqrt(0.02), 1e-12);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-7);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 5e-8);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 3e-8);
  const YAML::Node step = c.json["modes"]["step"];
  EXPECT_EQ(step["forward"]["iterations"].as<int>(), 10);
  EXPECT_TRUE(step["forward"]["fixed_budget"].as<bool>());
  expectStepGapNear(c, 1.09e-5, 0.133);
}

// configs/paper/pretension_mpc.yaml: the model of pretension_jt.yaml with its Jacobian
// preconditioned by the kept Hessian factor (the MPC's faster tick). Measured: J vs FD step
// 1.73e-9, static 7.2e-10, VJP 6.7e-11 (PCG to the same tolerance as with the PD matrix, the
// factor's few iterations leave a smaller residual); the forward step is the same as
// pretension_jt's: 1.09e-5 m from the converged one, map derivative 0.133 off.
TEST(CheckModelCli, PretensionMpcWithTheHessianFactor) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/pretension_mpc.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-8);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 5e-9);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 1e-9);
  EXPECT_EQ(c.json["modes"]["step"]["jacobian"]["method"].as<std::string>(), "krylov-hessian");
  expectStepGapNear(c, 1.09e-5, 0.133);
}

// configs/paper/multi_point_2d.yaml and multi_point_3d.yaml: the model kept for model-based
// controllers (the adaptive one does not read it); the authors' 121-node grid with contacts
// 66, 76, as a planar sheet and as a surface in 3D with bending. Measured: 2D J vs FD step
// 8.9e-9, static 5.3e-9, VJP 3.5e-9; fixed-budget step 1.26e-5 m from the converged map, its
// derivative 0.130 off. 3D: J vs FD step 2.8e-8, static 5.0e-8, VJP 1.4e-8; step gap 7.2e-6 m,
// derivative 0.066. Bounds ~5-10x above; gaps a factor 2 either way.
TEST(CheckModelCli, MultiPoint2dAsConfigured) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/multi_point_2d.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-7);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 5e-8);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 3e-8);
  expectStepGapNear(c, 1.26e-5, 0.130);
}

TEST(CheckModelCli, MultiPoint3dSurfaceAsConfigured) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/multi_point_3d.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 2e-7);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 3e-7);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 1e-7);
  expectStepGapNear(c, 7.21e-6, 0.0664);
}

// configs/paper/surface_bending_mpc.yaml: the 3D surface of multi_point_3d.yaml with gravity
// out of its plane, settled (pd `settle: true`), contacts 113, 117. Measured: J vs FD step
// 1.17e-8, static 4.31e-8, VJP 1.53e-8 (bounds ~5-10x above). Under gravity the authors' 10
// local/global iterations are far from the converged step: 5.64e-4 m, its derivative 0.312 off
// (without gravity 7.2e-6 m); the controller's Jacobian is the static one.
TEST(CheckModelCli, SurfaceBendingUnderGravityAsConfigured) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/surface_bending_mpc.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-7);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 3e-7);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 1e-7);
  expectStepGapNear(c, 5.64e-4, 0.312);
}

// configs/hardware/: the bench's 0.13 m phantom model (E 5 kPa), the authors' 11 x 11 grid
// numbering at 0.013 m; 3D surface (multi-point, contacts 66, 76) and 2D (pre-tension, 77,
// 118). Measured: 3D J vs FD step 4.0e-8, static 1.2e-7, VJP 2.1e-8; step gap 3.06e-5 m,
// derivative 0.0987. 2D: J vs FD step 9.3e-9, static 5.4e-9, VJP 7.1e-9; step gap 3.9e-5 m,
// derivative 0.248. Bounds ~3-10x above; gaps a factor 2 either way.
TEST(CheckModelCli, HardwareBenchModelsAsConfigured) {
  const Checked c3 =
      checkModel(std::string(PROJECT_CONFIG_DIR) + "/hardware/multi_point_bench.yaml");
  expectPassedWithConvergedReference(c3, 1e-8);
  if (c3.json.IsMap()) {
    EXPECT_EQ(c3.json["nodes"].as<int>(), 121);
    EXPECT_LT(number(c3.json["jacobian_fd_max_rel_error"]["step"]), 2e-7);
    EXPECT_LT(number(c3.json["jacobian_fd_max_rel_error"]["static"]), 5e-7);
    EXPECT_LT(number(c3.json["vjp_rel_error"]), 1e-7);
    expectStepGapNear(c3, 3.06e-5, 0.0987);
  }
  const Checked c2 =
      checkModel(std::string(PROJECT_CONFIG_DIR) + "/hardware/pretension_bench.yaml");
  expectPassedWithConvergedReference(c2, 1e-8);
  if (!c2.json.IsMap()) return;
  EXPECT_EQ(c2.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c2.json["jacobian_fd_max_rel_error"]["step"]), 5e-8);
  EXPECT_LT(number(c2.json["jacobian_fd_max_rel_error"]["static"]), 5e-8);
  EXPECT_LT(number(c2.json["vjp_rel_error"]), 5e-8);
  expectStepGapNear(c2, 3.9e-5, 0.248);
}

// configs/liver/liver_retraction_jt.yaml: 1309 nodes, 1 contact, pd defaults for step (10
// local/global iterations to 1e-6 m, not a fixed budget: it stops at 1.6e-6 m, unconverged),
// jacobian preconditioner hessian. Measured (31 s on a loaded 2-core host): J vs FD step
// 6.1e-9, static 2.1e-9, VJP 9.7e-9 (the old fixed 1e-8 bound failed it at 2.0e-8 with
// Newton forced; bounds ~10x above); the step is 4.9e-6 m from the converged map, its
// derivative 0.017 off.
TEST(CheckModelCli, LiverAsConfigured) {
  const Checked c =
      checkModel(std::string(PROJECT_CONFIG_DIR) + "/liver/liver_retraction_jt.yaml", {}, 400);
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 1309);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 6e-8);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 3e-8);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 1e-7);
  const YAML::Node step = c.json["modes"]["step"];
  EXPECT_FALSE(step["forward"]["converged"].as<bool>());
  EXPECT_FALSE(step["forward"]["fixed_budget"].as<bool>());
  expectStepGapNear(c, 4.86e-6, 0.0172);
}

// A tet mesh read from a Gmsh file with the pd defaults (tests/runtime/configs/gmsh_tets):
// the situation in which check-model used to FAIL (its differences taken on local/global
// solves converged to ~1e-6 m with a step of ~8e-7 m). Measured: J vs FD step 1.5e-8, static
// 1.9e-8, VJP 6.3e-9; the pipeline's own step converges (9 iterations), so no gap.
TEST(CheckModelCli, GmshTetMeshWithPdDefaults) {
  const Checked c = checkModel(std::string(TEST_CONFIG_DIR) + "/gmsh_tets/block_pd_defaults.yaml");
  expectPassedWithConvergedReference(c, 1e-8);
  if (!c.json.IsMap()) return;
  EXPECT_EQ(c.json["nodes"].as<int>(), 80);
  EXPECT_EQ(c.json["elements"].as<int>(), 216);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1.5e-7);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["static"]), 2e-7);
  EXPECT_LT(number(c.json["vjp_rel_error"]), 6e-8);
  EXPECT_TRUE(c.json["modes"]["step"]["forward"]["converged"].as<bool>());
  EXPECT_FALSE(c.json["pipeline_vs_converged"].IsDefined());
}

std::vector<std::string> toyArgs(double jacobian_error) {
  return {"--plugin-path", TEST_PLUGIN_DIR, "--set",
          "model.jacobian_error=" + std::to_string(jacobian_error)};
}

// The toy model is linear with an exact Jacobian: FD reproduces it to round-off, and the
// toy offers no converging solver (its own solves are exact), so the reference is the model
// as configured.
TEST(CheckModelCli, AnExactToyModelPassesWithItsOwnSolves) {
  const Checked c = checkModel(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml", toyArgs(0));
  ASSERT_EQ(c.cli.status, 0) << c.cli.out << c.cli.err;
  EXPECT_EQ(c.json["verdict"].as<std::string>(), "passed");
  EXPECT_NE(c.json["reference"]["forward_solver"].as<std::string>().find("as configured"),
            std::string::npos);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-8);
  EXPECT_DOUBLE_EQ(number(c.json["modes"]["step"]["vjp_bound"]), 1e-8);  // no tolerance stated
}

// A Jacobian 0.1 % off is FAILED, with that error measured exactly.
TEST(CheckModelCli, AWrongJacobianFails) {
  const Checked c =
      checkModel(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml", toyArgs(1e-3));
  EXPECT_EQ(c.cli.status, 1) << c.cli.out << c.cli.err;
  ASSERT_TRUE(c.json.IsMap()) << c.cli.out;
  EXPECT_EQ(c.json["verdict"].as<std::string>(), "FAILED");
  for (const char* mode : {"step", "static"}) {
    EXPECT_FALSE(c.json["modes"][mode]["passed"].as<bool>());
    EXPECT_NEAR(number(c.json["jacobian_fd_max_rel_error"][mode]), 1e-3, 1e-8) << mode;
  }
  EXPECT_NE(c.cli.out.find("check-model: FAILED"), std::string::npos) << c.cli.out;
}

// `contacts: auto`: the model is checked at the contacts the affordance ranking picks (as
// `run` builds the pipeline: 113/115, the best pair of the file's header), and check-model
// says which. The model is pretension_mpc's (121 nodes). Measured: J vs FD step 8.5e-9,
// static 7.6e-9; bound 1e-7 as PretensionAsConfigured's.
TEST(CheckModelCli, AnAffordancePipelineIsCheckedAtTheRankingsContacts) {
  const Checked c = checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/affordance_83_93.yaml");
  ASSERT_EQ(c.cli.status, 0) << c.cli.out << c.cli.err;
  EXPECT_NE(c.cli.out.find("contacts: auto -> [113, 115]"), std::string::npos) << c.cli.out;
  ASSERT_TRUE(c.json.IsMap());
  EXPECT_EQ(c.json["verdict"].as<std::string>(), "passed");
  EXPECT_EQ(c.json["contacts"].as<int>(), 2);
  EXPECT_EQ(c.json["model_section"].as<std::string>(), "model");
  EXPECT_EQ(c.json["contact_nodes"][0].as<int>(), 113);
  EXPECT_EQ(c.json["contact_nodes"][1].as<int>(), 115);
  EXPECT_EQ(c.json["nodes"].as<int>(), 121);
  EXPECT_LT(number(c.json["jacobian_fd_max_rel_error"]["step"]), 1e-7);
}

// Without a `model:` (a model-free controller) the world's model is checked, and said so:
// strain_limit_adaptive.yaml's plant (441 nodes, Newton to 1e-9 m).
TEST(CheckModelCli, WithoutAModelTheWorldsModelIsChecked) {
  const Checked c =
      checkModel(std::string(PROJECT_CONFIG_DIR) + "/paper/strain_limit_adaptive.yaml");
  ASSERT_EQ(c.cli.status, 0) << c.cli.out << c.cli.err;
  EXPECT_NE(c.cli.out.find("checking the world's (world.model)"), std::string::npos) << c.cli.out;
  ASSERT_TRUE(c.json.IsMap());
  EXPECT_EQ(c.json["verdict"].as<std::string>(), "passed");
  EXPECT_EQ(c.json["nodes"].as<int>(), 441);
  EXPECT_EQ(c.json["contacts"].as<int>(), 2);
  EXPECT_EQ(c.json["model_section"].as<std::string>(), "world.model");
}

// The terminal gets the verdict and its figures; the JSON stays in check.json.
TEST(CheckModelCli, PrintsTheVerdictNotTheJson) {
  const Checked c = checkModel(std::string(TEST_CONFIG_DIR) + "/toy_model_based.yaml", toyArgs(0));
  ASSERT_EQ(c.cli.status, 0) << c.cli.out << c.cli.err;
  EXPECT_EQ(c.cli.out.find('{'), std::string::npos) << c.cli.out;
  EXPECT_NE(c.cli.out.find("check-model: passed"), std::string::npos) << c.cli.out;
  EXPECT_NE(c.cli.out.find("J vs FD"), std::string::npos) << c.cli.out;
}

// The top-level `model:` section of a pipeline file, as written (empty without one).
std::string modelSection(const fs::path& path) {
  std::ifstream in(path);
  std::string line, section;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("model:", 0) == 0) {
      inside = true;
    } else if (inside && !line.empty() && line[0] != ' ' && line[0] != '#') {
      break;
    }
    if (inside) section += line + "\n";
  }
  return section;
}

// Every pipeline under configs/ with a model has a test above asserting its figures, or a
// `model:` section identical to one that has (the controller pipelines of one scene, e.g.
// paper/strain_limit_77_118_mpc.yaml, share pretension_jt.yaml's model; the check is of the
// model).
TEST(CheckModelCli, EveryShippedPipelineWithAModelIsChecked) {
  const std::set<std::string> checked = {
      "paper/pretension_jt.yaml",        "paper/pretension_mpc.yaml",
      "paper/multi_point_2d.yaml",       "paper/multi_point_3d.yaml",
      "paper/surface_bending_mpc.yaml",  "liver/liver_retraction_jt.yaml",
      "hardware/multi_point_bench.yaml", "hardware/pretension_bench.yaml"};
  std::set<std::string> checked_models;
  for (const std::string& c : checked)
    checked_models.insert(modelSection(fs::path(PROJECT_CONFIG_DIR) / c));
  int with_model = 0, checked_found = 0;
  for (const auto& entry : fs::recursive_directory_iterator(PROJECT_CONFIG_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string model = modelSection(entry.path());
    if (model.empty()) continue;
    ++with_model;
    const std::string relative = fs::relative(entry.path(), PROJECT_CONFIG_DIR).string();
    if (checked.count(relative)) {
      ++checked_found;
      continue;
    }
    EXPECT_TRUE(checked_models.count(model))
        << relative << " has no check-model test here and a model of its own";
  }
  EXPECT_EQ(checked_found, static_cast<int>(checked.size()));
  EXPECT_GE(with_model, checked_found);
}

}  // namespace
}  // namespace softafford
