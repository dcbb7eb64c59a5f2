// PD vs FEM on the liver (paper Fig. 6a): the pd plugin's model and the fem model with the
// same mesh, material (E = 3000 Pa, nu = 0.3), fixed base and tool node pushed by
// [0.025, 0, 0] m, both at quasi-static equilibrium; per-node NMSE (core::compareStaticResponse).
// Writes fem_pd_nmse.csv into the test's temporary folder.
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_model.hpp"
#include "liver_scene.hpp"
#include "model_comparison.hpp"
#include "pd_model.hpp"

namespace softafford::fem {
namespace {

TEST(PdVersusFem, LiverPushedByTwentyFiveMillimetres) {
  const Mesh mesh = testing::loadLiver();
  const NodeList base = testing::liverBase(mesh);
  pd::PdSettings pd_settings;
  pd_settings.material.youngs_modulus = 3000.0;
  pd_settings.material.poisson_ratio = 0.3;
  pd::PdModel pd(mesh, base, pd_settings);
  for (MaterialLaw law : {MaterialLaw::Corotational, MaterialLaw::NeoHookean}) {
    FemSettings s;
    s.elastic.law = law;
    s.elastic.youngs_modulus = 3000.0;
    s.elastic.poisson_ratio = 0.3;
    s.fixed = base;
    FemModel fem(mesh, s);
    const int tool = testing::liverToolNode(mesh);
    const core::ModelComparison c =
        core::compareStaticResponse(pd, fem, {tool}, Vector3(0.025, 0, 0));
    ASSERT_TRUE(c.converged()) << c.model_report.message << " / " << c.reference_report.message;
    std::printf(
        "PD vs FEM (%s): nmse_mean %.4e, nmse_max %.4e at node %d, relative L2 %.4f, "
        "max |u| PD %.4f m / FEM %.4f m, ubar %.4f m\n",
        materialLawName(law), c.nmse_mean, c.nmse_max, c.nmse_max_node, c.relative_l2,
        c.max_displacement_model, c.max_displacement_reference, std::sqrt(c.normaliser));
    core::writeNmseCsv(c, mesh,
                       ::testing::TempDir() + "fem_pd_nmse_" + materialLawName(law) + ".csv");
    // PD's corotated + volume energy is not FEM's law (its bulk term is weaker, physics.md
    // sec. 1), but on a displacement-driven problem the fields are close: measured nmse_mean
    // 7.2e-4 (corotational) and 3.8e-4 (neo-Hookean), nmse_max 1.8e-2 / 9.2e-3 (next to the
    // tool node).
    EXPECT_LT(c.nmse_mean, 5e-3);
    EXPECT_LT(c.nmse_max, 0.1);
  }
}

}  // namespace
}  // namespace softafford::fem
