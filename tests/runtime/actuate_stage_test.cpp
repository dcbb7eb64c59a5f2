// The actuate stage: the action split over the actuator bindings, the tool positions each
// reports collected in pipeline contact order, and the first fault.
#include "actuate_stage.hpp"

#include <gtest/gtest.h>

namespace softafford::core {
namespace {

/// Records its commands; reports its tools at `tools_offset` + the sum of its commands (or a
/// wrong-sized vector), and faults on command number `fault_at` (0-based, -1: never).
class FakeActuator final : public Actuator {
 public:
  explicit FakeActuator(int fault_at = -1, bool wrong_size = false)
      : fault_at_(fault_at), wrong_size_(wrong_size) {}
  void configureContacts(int, const Vector& rest) override { tools_ = rest; }
  ActuatorStatus command(const Vector& displacement) override {
    commands.push_back(displacement);
    if (static_cast<int>(commands.size()) - 1 == fault_at_) return {false, "over current"};
    tools_ += displacement;
    return {};
  }
  Vector toolPositions() const override { return wrong_size_ ? Vector::Zero(1) : tools_; }
  void stop() noexcept override {}
  std::vector<Vector> commands;

 private:
  int fault_at_;
  bool wrong_size_;
  Vector tools_;
};

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Index>(values.size()));
  Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(ActuateStage, SplitsTheActionOverTheBindingsAndCollectsTheToolPositions) {
  // Three 2D contacts: arm "a" drives contacts 2 and 0 (in that order), arm "b" contact 1.
  const Vector rest = vec({0.0, 0.0, 1.0, 1.0, 2.0, 2.0});
  auto a = std::make_shared<FakeActuator>(), b = std::make_shared<FakeActuator>();
  a->configureContacts(2, vec({2.0, 2.0, 0.0, 0.0}));
  b->configureContacts(2, vec({1.0, 1.0}));
  std::vector<ActuatorBinding> bindings = {{a, {2, 0}, "a"}, {b, {1}, "b"}};
  ActuateStage stage(bindings, 2, rest);
  EXPECT_EQ(stage.toolPositions(), rest);

  EXPECT_EQ(stage.command(vec({0.1, 0.2, 0.3, 0.4, 0.5, 0.6})), "");
  ASSERT_EQ(a->commands.size(), 1u);
  EXPECT_EQ(a->commands[0], vec({0.5, 0.6, 0.1, 0.2}));
  ASSERT_EQ(b->commands.size(), 1u);
  EXPECT_EQ(b->commands[0], vec({0.3, 0.4}));
  EXPECT_TRUE(stage.toolPositions().isApprox(vec({0.1, 0.2, 1.3, 1.4, 2.5, 2.6}), 1e-15));
}

TEST(ActuateStage, AFaultNamesTheActuatorAndTheLaterOnesAreNotCommanded) {
  auto a = std::make_shared<FakeActuator>(1), b = std::make_shared<FakeActuator>();
  a->configureContacts(2, vec({0.0, 0.0}));
  b->configureContacts(2, vec({1.0, 1.0}));
  std::vector<ActuatorBinding> bindings = {{a, {0}, "left arm"}, {b, {1}, "right arm"}};
  ActuateStage stage(bindings, 2, vec({0.0, 0.0, 1.0, 1.0}));
  EXPECT_EQ(stage.command(vec({0.1, 0.0, 0.2, 0.0})), "");
  EXPECT_EQ(stage.command(vec({0.1, 0.0, 0.2, 0.0})), "left arm: over current");
  EXPECT_EQ(a->commands.size(), 2u);
  EXPECT_EQ(b->commands.size(), 1u);  // not commanded after the fault
  // The faulted step's tool positions are not taken: those of the first step stay.
  EXPECT_TRUE(stage.toolPositions().isApprox(vec({0.1, 0.0, 1.2, 1.0}), 1e-15));
}

TEST(ActuateStage, AnActuatorReportingAWrongSizeKeepsItsContactsPreviousPositions) {
  auto a = std::make_shared<FakeActuator>(-1, true), b = std::make_shared<FakeActuator>();
  a->configureContacts(2, vec({0.0, 0.0}));
  b->configureContacts(2, vec({1.0, 1.0}));
  std::vector<ActuatorBinding> bindings = {{a, {0}, "a"}, {b, {1}, "b"}};
  ActuateStage stage(bindings, 2, vec({0.0, 0.0, 1.0, 1.0}));
  EXPECT_EQ(stage.command(vec({0.1, 0.0, 0.2, 0.0})), "");
  EXPECT_TRUE(stage.toolPositions().isApprox(vec({0.0, 0.0, 1.2, 1.0}), 1e-15));
}

}  // namespace
}  // namespace softafford::core
