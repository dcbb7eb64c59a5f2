// The world stage: a simulated world advanced to the end of each control period, the run's
// strain figures (max over steps, total energy after the last step), frames every N steps.
#include "world_stage.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>

#include "cli_runner.hpp"

namespace softafford::core {
namespace {

/// A world whose strain after each advance is scripted; records advances and frames.
class ScriptedWorld final : public SimulatedWorld {
 public:
  void configureMarkers(int, const Vector&) override {}
  std::optional<MarkerFrame> latest(double) override { return std::nullopt; }
  void configureContacts(int, const Vector&) override {}
  ActuatorStatus command(const Vector&) override { return {}; }
  Vector toolPositions() const override { return {}; }
  void stop() noexcept override {}
  void advanceTo(double t) override {
    advances.push_back(t);
    if (!strains.empty()) {
      current = strains.front();
      strains.pop_front();
    }
  }
  std::optional<WorldStrain> strain(StrainMeasure measure) const override {
    measures.push_back(measure);
    return current;
  }
  void writeFrame(const std::string& directory, int step, double t,
                  const Vector& targets) override {
    frames.push_back({static_cast<double>(step), t, static_cast<double>(targets.size())});
    directories.push_back(directory);
  }
  std::deque<std::optional<WorldStrain>> strains;
  std::optional<WorldStrain> current;
  std::vector<double> advances;
  mutable std::vector<StrainMeasure> measures;
  std::vector<std::vector<double>> frames;  // step, t, target size
  std::vector<std::string> directories;
};

TEST(WorldStage, AdvancesEachPeriodAndKeepsTheMaxStrainAndTheLastEnergy) {
  ScriptedWorld world;
  world.strains = {WorldStrain{1.10, 0.5}, WorldStrain{1.30, 0.7}, WorldStrain{1.20, 0.9}};
  WorldStage stage(&world, nullptr, StrainMeasure::MaxStretch, 0, "unused");
  EXPECT_FALSE(stage.maxStrain());
  const Vector targets = Vector::Zero(4);
  EXPECT_EQ(stage.afterStep(0, 0.0, 0.01, targets), 1.10);
  EXPECT_EQ(stage.afterStep(1, 0.01, 0.01, targets), 1.30);
  EXPECT_EQ(stage.afterStep(2, 0.02, 0.01, targets), 1.20);
  ASSERT_EQ(world.advances.size(), 3u);
  EXPECT_NEAR(world.advances[2], 0.03, 1e-15);
  EXPECT_EQ(world.measures.back(), StrainMeasure::MaxStretch);
  EXPECT_EQ(stage.maxStrain(), 1.30);        // the max over the steps
  EXPECT_EQ(stage.finalTotalStrain(), 0.9);  // after the last step
  EXPECT_TRUE(world.frames.empty());         // frames_every 0
}

TEST(WorldStage, WritesFrameZeroAndThenEveryNthStepNumberedAfterTheStep) {
  ScriptedWorld world;
  const std::string dir = test::freshDir("frames") + "/frames";
  WorldStage stage(&world, nullptr, StrainMeasure::AreaRatio, 2, dir);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  stage.writeInitialFrame();
  const Vector targets = Vector::Zero(4);
  for (int step = 0; step < 5; ++step) stage.afterStep(step, 0.01 * step, 0.01, targets);
  // Frame 0 before any action (no targets), then after steps 0, 2, 4 as frames 1, 3, 5.
  ASSERT_EQ(world.frames.size(), 4u);
  EXPECT_EQ(world.frames[0], (std::vector<double>{0, 0.0, 0}));
  EXPECT_EQ(world.frames[1][0], 1);
  EXPECT_EQ(world.frames[2][0], 3);
  EXPECT_EQ(world.frames[3][0], 5);
  EXPECT_NEAR(world.frames[3][1], 0.05, 1e-15);
  EXPECT_EQ(world.frames[3][2], 4);
  EXPECT_EQ(world.directories[0], dir);
  EXPECT_FALSE(stage.maxStrain());  // the world reports no strain
}

TEST(WorldStage, OnTheBenchWithoutAModelThereIsNothingToAdvanceOrMeasure) {
  WorldStage stage(nullptr, nullptr, StrainMeasure::AreaRatio, 1, "never-created");
  stage.writeInitialFrame();
  EXPECT_FALSE(stage.afterStep(0, 0.0, 0.01, Vector()));
  EXPECT_FALSE(std::filesystem::exists("never-created"));
}

}  // namespace
}  // namespace softafford::core
