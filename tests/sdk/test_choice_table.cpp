// ChoiceTable: one table gives a choice's allowed names (schema, listing, error message) and
// its enum; Value::written tells a key the user wrote from a schema default.
#include <gtest/gtest.h>

#include "softafford/choice_table.hpp"
#include "softafford/parameter_schema.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

enum class Solver { LocalGlobal, Newton, Gauss };
constexpr auto kSolvers = choiceTable<Solver>({
    {"local_global", Solver::LocalGlobal},
    {"newton", Solver::Newton},
    {"gauss", Solver::Gauss},
});
static_assert(kSolvers.find("newton") == Solver::Newton);
static_assert(kSolvers.name(Solver::Gauss) == "gauss");
static_assert(!kSolvers.find("Newton").has_value());  // names are exact

ParameterSchema solverSchema() {
  ParameterSchema s;
  s.allowKey("plugin");
  s.choice("solver", kSolvers, Solver::Newton).doc("forward solver");
  s.choice("fallback", kSolvers).optional();
  auto sub = std::make_shared<ParameterSchema>();
  sub->choice("solver", kSolvers, Solver::LocalGlobal);
  s.section("inner", sub);
  return s;
}

struct Validated {
  Value root;
  std::vector<Diagnostic> out;
  const Value& model() const { return root.at("model"); }
};

Validated validate(const std::string& yaml) {
  Validated v{core::parseYamlString(yaml, "cfg.yaml"), {}};
  solverSchema().validate(*v.root.find("model"), "pd", v.out);
  return v;
}

TEST(ChoiceTable, NamesAndDefaultComeFromTheTable) {
  const ParameterSchema s = solverSchema();
  const ParameterSpec* spec = s.find("solver");
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(spec->choiceList(), (std::vector<std::string>{"local_global", "newton", "gauss"}));
  EXPECT_EQ(spec->defaultVal()->asString(), "newton");
  // What `softafford plugins NAME` prints for the key.
  EXPECT_EQ(spec->summary(), "one of local_global, newton, gauss, default newton");
  EXPECT_EQ(s.find("fallback")->summary(), "one of local_global, newton, gauss, optional");
}

TEST(ChoiceTable, ReadsTheValidatedValueAsTheEnum) {
  const Validated v = validate("model:\n  solver: gauss\n");
  ASSERT_TRUE(v.out.empty()) << v.out[0].str();
  EXPECT_EQ(kSolvers.read(v.model(), "solver"), Solver::Gauss);
  EXPECT_EQ(kSolvers.read(v.model().at("inner"), "solver"), Solver::LocalGlobal);  // default
  const Validated d = validate("model: {}\n");
  EXPECT_EQ(kSolvers.read(d.model(), "solver"), Solver::Newton);
}

TEST(ChoiceTable, AnUnknownNameListsTheTable) {
  const Validated v = validate("model:\n  solver: newtn\n");
  ASSERT_EQ(v.out.size(), 1u);
  EXPECT_EQ(v.out[0].str(),
            "cfg.yaml:2:11: error: model.solver (pd): expected one of local_global, newton, "
            "gauss; got 'newtn' (did you mean 'newton'?)");
}

TEST(ChoiceTable, ReadingAnUnvalidatedNameIsAConfigErrorAtTheKey) {
  const Value root = core::parseYamlString("solver: newtn\n", "cfg.yaml");
  try {
    kSolvers.read(root, "solver", "pd");
    ADD_FAILURE() << "an unknown name was read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cfg.yaml:1:9: error: solver (pd): expected one of local_global, newton, gauss; "
              "got \"newtn\"");
  }
}

TEST(ValueWritten, TellsAUserKeyFromASchemaDefault) {
  const Validated v = validate("model:\n  fallback: gauss\n  inner: {}\n");
  ASSERT_TRUE(v.out.empty()) << v.out[0].str();
  const Value& m = v.model();
  EXPECT_TRUE(m.written("fallback"));
  EXPECT_FALSE(m.written("solver"));  // filled in from the default
  EXPECT_TRUE(m.has("solver"));
  EXPECT_TRUE(m.at("solver").isDefault());
  EXPECT_FALSE(m.at("inner").written("solver"));
  EXPECT_FALSE(m.written("absent"));
  // A section the user left out is a default, and so is everything inside it.
  const Validated bare = validate("model:\n  solver: newton\n");
  EXPECT_TRUE(bare.model().written("solver"));  // written, though equal to the default
  EXPECT_FALSE(bare.model().written("inner"));
  EXPECT_TRUE(bare.model().at("inner").at("solver").isDefault());
  // A value built in code counts as written.
  Value built = Value::map();
  built.set("solver", Value::string("gauss"));
  EXPECT_TRUE(built.written("solver"));
}

}  // namespace
}  // namespace softafford
