// PD vs FEM on the liver (paper Fig. 6a): the pd plugin's model and the fem model with the
// same mesh, material (E = 3000 Pa, nu = 0.3, 1000 kg/m^3) and fixed base, both at
// quasi-static equilibrium; per-node NMSE (core::compareStaticResponse). Two loads:
// - the tool node pushed by [0.025, 0, 0] m, no gravity (the paper's case). A prescribed
//   displacement without body forces cannot see E (it cancels): a PD with both weights x10
//   gives the same field;
// - gravity, nothing pushed: the sag scales with density * g / E, so a PD too stiff, or with
//   the wrong Poisson ratio, is far off (the negative controls).
// Writes fem_pd_nmse_*.csv into the test's temporary folder.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "fem_model.hpp"
#include "liver_scene.hpp"
#include "model_comparison.hpp"
#include "pd_model.hpp"

namespace softafford::fem {
namespace {

constexpr double kYoung = 3000.0, kPoisson = 0.3, kDensity = 1000.0;  // Pa, -, kg/m^3
// Gravity reduced to 0.1 m/s^2 (along -z): the liver of E = 3000 Pa then sags by 2.5 mm (1.4 %
// of its height), the small-strain range where PD and both FEM laws agree. At 1 m/s^2 (3 cm)
// the two FEM laws already differ by 17 % in max |u| and PD lies between them (nmse_mean
// 7.6e-3 / 8.3e-3).
constexpr double kGravity = 0.1;

struct Scene {
  Mesh mesh = testing::loadLiver();
  NodeList base = testing::liverBase(mesh);
  int tool = testing::liverToolNode(mesh);
};

const Scene& liver() {
  static const Scene scene;
  return scene;
}

// Compares a PD (settings edited by `edit`) with the FEM of `law`, loaded by gravity or by the
// push of the tool node.
core::ModelComparison compare(MaterialLaw law, bool gravity,
                              const std::function<void(pd::PdSettings&)>& edit = {}) {
  const Scene& scene = liver();
  pd::PdSettings pd_settings;
  pd_settings.material.youngs_modulus = kYoung;
  pd_settings.material.poisson_ratio = kPoisson;
  pd_settings.material.density = kDensity;
  if (gravity) pd_settings.gravity = Vector3(0, 0, -kGravity);
  if (edit) edit(pd_settings);
  pd::PdModel pd(scene.mesh, scene.base, pd_settings);
  FemSettings s;
  s.elastic.law = law;
  s.elastic.youngs_modulus = kYoung;
  s.elastic.poisson_ratio = kPoisson;
  s.elastic.density = kDensity;
  if (gravity) s.gravity = Vector3(0, 0, -kGravity);
  s.fixed = scene.base;
  FemModel fem(scene.mesh, s);
  const core::ModelComparison c =
      gravity ? core::compareStaticResponse(pd, fem, {}, Vector())
              : core::compareStaticResponse(pd, fem, {scene.tool}, Vector3(0.025, 0, 0));
  EXPECT_TRUE(c.converged()) << c.model_report.message << " / " << c.reference_report.message;
  std::printf(
      "PD vs FEM (%s, %s): nmse_mean %.4e, nmse_max %.4e at node %d, relative L2 %.4f, "
      "max |u| PD %.4f m / FEM %.4f m, ubar %.4f m\n",
      materialLawName(law), gravity ? "gravity" : "push", c.nmse_mean, c.nmse_max, c.nmse_max_node,
      c.relative_l2, c.max_displacement_model, c.max_displacement_reference,
      std::sqrt(c.normaliser));
  return c;
}

void writeCsv(const core::ModelComparison& c, MaterialLaw law, const char* load) {
  core::writeNmseCsv(
      c, liver().mesh,
      ::testing::TempDir() + "fem_pd_nmse_" + load + "_" + materialLawName(law) + ".csv");
}

TEST(PdVersusFem, LiverPushedByTwentyFiveMillimetres) {
  // PD's corotated + volume energy is not FEM's law (its bulk term is weaker, physics.md
  // sec. 1), but on a displacement-driven problem the fields are close. Measured nmse_mean
  // 7.2e-4 (corotational) and 3.8e-4 (neo-Hookean), nmse_max 1.8e-2 / 9.2e-3 (next to the
  // tool node); bounds 1e-3 and 2.5e-2.
  double neo_hookean = 0.0;
  for (MaterialLaw law : {MaterialLaw::Corotational, MaterialLaw::NeoHookean}) {
    const core::ModelComparison c = compare(law, false);
    writeCsv(c, law, "push");
    EXPECT_LT(c.nmse_mean, 1e-3) << materialLawName(law);
    EXPECT_LT(c.nmse_max, 2.5e-2) << materialLawName(law);
    neo_hookean = c.nmse_mean;
  }
  // Why the gravity case below exists: with both PD weights x10 (E x10) the pushed field is
  // the same (measured: 3.8196e-4 both, equal to 5 digits; bound 1e-3 relative).
  const double stiff = compare(MaterialLaw::NeoHookean, false, [](pd::PdSettings& s) {
                         s.material.strain_stiffness = 10 * 2 * s.material.mu();
                         s.material.volume_stiffness = 10 * 3 * s.material.lambda();
                       }).nmse_mean;
  EXPECT_NEAR(stiff, neo_hookean, 1e-3 * neo_hookean);
}

TEST(PdVersusFem, LiverSaggingUnderGravity) {
  // Measured nmse_mean 4.2e-5 (corotational) and 3.7e-5 (neo-Hookean), nmse_max 2.2e-4 /
  // 1.9e-4; bounds 1e-4 and 5e-4.
  for (MaterialLaw law : {MaterialLaw::Corotational, MaterialLaw::NeoHookean}) {
    const core::ModelComparison c = compare(law, true);
    writeCsv(c, law, "gravity");
    EXPECT_LT(c.nmse_mean, 1e-4) << materialLawName(law);
    EXPECT_LT(c.nmse_max, 5e-4) << materialLawName(law);
  }
}

TEST(PdVersusFem, UnderGravityAWrongPdFails) {
  // Negative controls against the neo-Hookean FEM under gravity, each far above the bound of
  // 1e-4: both PD weights x10 (as E x10; measured 0.81), the strain weight alone x10 (0.77),
  // nu 0.45 instead of 0.3 (2.1e-2).
  const double too_stiff = compare(MaterialLaw::NeoHookean, true, [](pd::PdSettings& s) {
                             s.material.strain_stiffness = 10 * 2 * s.material.mu();
                             s.material.volume_stiffness = 10 * 3 * s.material.lambda();
                           }).nmse_mean;
  EXPECT_GT(too_stiff, 0.1);
  const double strain_weight = compare(MaterialLaw::NeoHookean, true, [](pd::PdSettings& s) {
                                 s.material.strain_stiffness = 10 * 2 * s.material.mu();
                               }).nmse_mean;
  EXPECT_GT(strain_weight, 0.1);
  const double poisson = compare(MaterialLaw::NeoHookean, true, [](pd::PdSettings& s) {
                           s.material.poisson_ratio = 0.45;
                         }).nmse_mean;
  EXPECT_GT(poisson, 5e-3);
}

}  // namespace
}  // namespace softafford::fem
