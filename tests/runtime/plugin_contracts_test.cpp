// Contracts the compiler enforces: a controller's model is query-only, a feature's reference
// is set by an explicit non-const call, plugin creation is typed, and one table lists the
// plugin kinds. The static_asserts are the compile-fail checks: each concept is also shown
// to hold where the operation exists (a negative control), so none can pass vacuously.
#include <gtest/gtest.h>

#include <concepts>
#include <iterator>
#include <set>
#include <string>
#include <type_traits>

#include "feature_stack.hpp"
#include "plugin_registry.hpp"

namespace softafford {
namespace {

using core::FeatureStack;
using core::PluginLibrary;
using core::PluginLoadError;
using core::PluginRegistry;

// ---- ControlInput::model: queries compile, nothing that changes the model does.
using ControllerModel = std::remove_pointer_t<decltype(ControlInput::model)>;

template <class M>
concept CanStep = requires(M& m, const Vector& a) {
  m.step(a);
};
template <class M>
concept CanSolveStatic = requires(M& m, const Vector& a) {
  m.solveStatic(a);
};
template <class M>
concept CanReset = requires(M& m) {
  m.reset();
};
template <class M>
concept CanSetState = requires(M& m, const Vector& q) {
  m.setState(q, q);
};
template <class M>
concept CanSetContacts = requires(M& m, const NodeList& nodes) {
  m.setContacts(nodes);
};
template <class M>
concept CanSetMarkers = requires(M& m, std::vector<EmbeddedPoint> p) {
  m.setMarkers(p);
};
template <class M>
concept CanConvergeForwardSolves = requires(M& m) {
  m.convergeForwardSolves(1e-9);
};
template <class M>
concept CanQuery = requires(M& m, Matrix& J, Vector& out, const Vector& g, SparseMatrix* grad) {
  { m.jacobian(JacobianMode::Static, J) } -> std::same_as<SolveReport>;
  { m.vectorJacobianProduct(JacobianMode::Step, g, out) } -> std::same_as<SolveReport>;
  { m.markerMatrix() } -> std::same_as<const SparseMatrix&>;
  { m.markerPositions() } -> std::same_as<Vector>;
  { m.positions() } -> std::same_as<const Vector&>;
  { m.velocities() } -> std::same_as<const Vector&>;
  m.strain(StrainMeasure::AreaRatio, out, grad);
  { m.totalStrainEnergy() } -> std::same_as<double>;
  { m.mesh() } -> std::same_as<const Mesh&>;
  { m.timeStep() } -> std::same_as<double>;
  { m.fixedNodes() } -> std::same_as<const NodeList&>;
  { m.contactNodes() } -> std::same_as<const NodeList&>;
  { m.markers() } -> std::same_as<const std::vector<EmbeddedPoint>&>;
  { m.dimension() } -> std::same_as<int>;
  { m.nodeCount() } -> std::same_as<int>;
  { m.contactCount() } -> std::same_as<int>;
  { m.markerCount() } -> std::same_as<int>;
};

static_assert(std::is_same_v<ControllerModel, ModelQuery>);
static_assert(CanQuery<ControllerModel>);
static_assert(!CanStep<ControllerModel>, "a controller must not step the model");
static_assert(!CanSolveStatic<ControllerModel>);
static_assert(!CanReset<ControllerModel>);
static_assert(!CanSetState<ControllerModel>);
static_assert(!CanSetContacts<ControllerModel>);
static_assert(!CanSetMarkers<ControllerModel>);
static_assert(!CanConvergeForwardSolves<ControllerModel>);
// Negative controls: the concepts detect each operation on the full model, and the core can
// hand its DeformationModel to a controller without a cast.
static_assert(CanQuery<DeformationModel> && CanStep<DeformationModel> &&
              CanSolveStatic<DeformationModel> && CanReset<DeformationModel> &&
              CanSetState<DeformationModel> && CanSetContacts<DeformationModel> &&
              CanSetMarkers<DeformationModel> && CanConvergeForwardSolves<DeformationModel>);
static_assert(std::is_convertible_v<DeformationModel*, ControllerModel*>);
static_assert(!std::is_convertible_v<ControllerModel*, DeformationModel*>);

// ---- Features: the reference is set by a non-const call; target() reads it.
template <class F>
concept SetsReference = requires(F& f, const Vector& s) {
  f.setReference(s);
};
template <class F>
concept TargetIsAQuery = requires(const F& f) {
  { f.target() } -> std::same_as<Vector>;
};
template <class F>
concept TargetTakesMarkers = requires(const F& f, const Vector& s) {
  f.target(s);
};

static_assert(SetsReference<FeatureDescriptor>);
static_assert(!SetsReference<const FeatureDescriptor>, "setReference() must not be const");
static_assert(TargetIsAQuery<FeatureDescriptor>);
static_assert(!TargetTakesMarkers<FeatureDescriptor>);
// FeatureStack keeps run_loop's call features.target(s0); it sets the reference, so it is
// not callable on a const stack.
template <class S>
concept StackTarget = requires(S& stack, const Vector& s0) {
  { stack.target(s0) } -> std::same_as<Vector>;
};
static_assert(StackTarget<FeatureStack> && !StackTarget<const FeatureStack>);

// ---- Typed creation and the table of kinds.
template <class T>
concept Creatable = requires(PluginFactory& factory, const Value& section) {
  { factory.create<T>(section) } -> std::same_as<std::shared_ptr<T>>;
};
#define SOFTAFFORD_TEST_KIND(INTERFACE, ID, NAME)                  \
  static_assert(Creatable<INTERFACE>);                             \
  static_assert(pluginKindOf<INTERFACE> == PluginKind::INTERFACE); \
  static_assert(static_cast<int>(pluginKindOf<INTERFACE>) == ID);
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_TEST_KIND)
#undef SOFTAFFORD_TEST_KIND
static_assert(!PluginInterface<ModelQuery> && !Creatable<ModelQuery>,
              "the controller's view of a model is not a plugin kind");
static_assert(!PluginInterface<int>);
static_assert(std::size(kPluginKinds) == 7);

TEST(PluginKinds, EveryKindOfTheTableHasADistinctNameThatRoundTrips) {
  std::set<std::string> names;
  for (PluginKind kind : kPluginKinds) {
    const std::string name = pluginKindName(kind);
    EXPECT_NE(name, "unknown");
    EXPECT_EQ(pluginKindFromName(name), kind) << name;
    EXPECT_TRUE(isPluginKind(static_cast<int>(kind))) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), std::size(kPluginKinds));
  EXPECT_EQ(std::string(pluginKindName(PluginKind::SimulatedWorld)), "world");
  EXPECT_FALSE(isPluginKind(0));
  EXPECT_FALSE(isPluginKind(8));
  EXPECT_FALSE(pluginKindFromName("models").has_value());
}

Value testFeatureSection() {
  Value section = Value::map();
  section.set("plugin", Value::string("test_feature"));
  section.set("offset", Value::reals({0.01, 0.0}));
  section.set("expect_markers", Value::integer(-1));
  return section;
}

TEST(TypedCreation, TheFactoryReturnsTheInterfaceOfTheKind) {
  PluginRegistry registry({TEST_PLUGIN_DIR}, stderrLogger());
  PluginFactory& factory = registry;  // what a plugin sees (PluginContext::factory)
  const std::shared_ptr<FeatureDescriptor> feature =
      factory.create<FeatureDescriptor>(testFeatureSection());
  ASSERT_NE(feature, nullptr);
  feature->configure(2, 1);
  feature->setReference(Vector::Constant(2, 0.5));
  EXPECT_DOUBLE_EQ(feature->target()[0], 0.51);  // s0 + offset
  EXPECT_DOUBLE_EQ(feature->target()[1], 0.5);
}

TEST(TypedCreation, AskingForAnotherKindIsAConfigErrorAtPlugin) {
  PluginRegistry registry({TEST_PLUGIN_DIR}, stderrLogger());
  PluginFactory& factory = registry;
  try {
    factory.create<Controller>(testFeatureSection());
    FAIL() << "a feature plugin was created as a controller";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a controller plugin"), std::string::npos)
        << e.what();
  }
}

TEST(TypedCreation, TheLibraryRefusesAnInstanceOfAnotherInterface) {
  const auto library =
      PluginLibrary::open(std::string(TEST_PLUGIN_DIR) + "/softafford_test_feature.so");
  PluginError error;
  try {
    PluginLibrary::create<Controller>(library, testFeatureSection(), PluginContext{}, error);
    FAIL() << "a feature library created a controller";
  } catch (const PluginLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("is a feature plugin, not a controller plugin"),
              std::string::npos)
        << e.what();
  }
}

TEST(PluginMacro, ASchemaFunctionNamedSchemaIsTheDescriptorsSchema) {
  // test_controller passes its schema function to SOFTAFFORD_PLUGIN as plain `schema`.
  const auto library =
      PluginLibrary::open(std::string(TEST_PLUGIN_DIR) + "/softafford_test_controller.so");
  const ParameterSpec* gain = library->schema().find("gain");
  ASSERT_NE(gain, nullptr);
  ASSERT_TRUE(gain->defaultVal().has_value());
  EXPECT_EQ(gain->defaultVal()->asReal(), 0.5);
  EXPECT_EQ(&library->schema(), library->descriptor().schema());  // built once
}

TEST(Loader, RefusesAPluginOfThePreviousAbiVersion) {
  const std::string file = std::string(BAD_PLUGIN_DIR) + "/oldabi/softafford_oldabi.so";
  std::string message = "(loaded)";
  try {
    PluginLibrary::open(file);
  } catch (const PluginLoadError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("plugin ABI version 2 does not match"), std::string::npos) << message;
  EXPECT_NE(message.find("ABI version " + std::to_string(kAbiVersion)), std::string::npos)
      << message;
  EXPECT_GT(kAbiVersion, 2u);
}

}  // namespace
}  // namespace softafford
