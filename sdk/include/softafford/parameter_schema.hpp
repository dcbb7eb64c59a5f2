// Parameter schemas: what a plugin (or the pipeline's top level) accepts.
//
// A plugin declares its schema once, as static data returned from its descriptor, so that
// `softafford plugins NAME` can list it without constructing anything. The core validates a
// section against it, reporting every problem in one pass, and fills in defaults.
//
//   ParameterSchema schema;
//   schema.real("youngs_modulus").unit("Pa").defaultValue(1e4).greaterThan(0)
//         .doc("Young's modulus E");
//   schema.choice("mode", kModes, Mode::Static).doc("Jacobian mode");  // a ChoiceTable
//   schema.realVector("size", 2, 3).unit("m").required().doc("edge lengths [Lx, Ly(, Lz)]");
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "softafford/choice_table.hpp"
#include "softafford/config_error.hpp"
#include "softafford/value.hpp"

namespace softafford {

class ParameterSchema;
enum class PluginKind : int;

/// The type of one parameter.
enum class ParameterType {
  Bool,
  Int,
  Real,
  String,
  Choice,       ///< a string from a fixed set
  Path,         ///< a file path; relative paths are resolved against the YAML file's folder
  RealVector,   ///< a list of reals (integers accepted) with a size range
  IntList,      ///< a list of integers (a single integer is accepted as a list of one)
  Section,      ///< a nested map validated against a sub-schema
  SectionList,  ///< a list of maps, each validated against a sub-schema
  Plugin,       ///< a nested plugin section {plugin: NAME, ...} of a given kind
  PluginList,   ///< a list of plugin sections of a given kind
  NodeSet,      ///< node selection: an index, a list of indices, or a map with one of
                ///< box: {min: [..], max: [..]}, plane: {point, normal, tolerance},
                ///< nearest: [x, y(, z)], all: true; or a list mixing these (union)
  PointRefs,    ///< list of points: each a node index, or {position: [x, y(, z)]}
  Any,          ///< anything; the plugin validates it itself (use sparingly)
};
const char* parameterTypeName(ParameterType type);

/// One declared parameter. Built fluently through ParameterSchema's adders.
class ParameterSpec {
 public:
  ParameterSpec(std::string name, ParameterType type);

  ParameterSpec& doc(std::string text);
  ParameterSpec& unit(std::string si_unit);  ///< "m", "Pa", "kg/m^3", "s", "" (dimensionless)
  ParameterSpec& required();
  ParameterSpec& defaultValue(Value v);
  ParameterSpec& defaultValue(double x);
  ParameterSpec& defaultValue(int x);
  ParameterSpec& defaultValue(std::int64_t x);
  ParameterSpec& defaultValue(bool b);
  ParameterSpec& defaultValue(const char* s);
  ParameterSpec& defaultValue(std::vector<double> xs);
  ParameterSpec& defaultValue(std::vector<int> xs);
  /// Optional without a default: absent stays absent (Value::has() is false).
  ParameterSpec& optional();
  /// Bounds on Int/Real, and on every element of RealVector/IntList.
  ParameterSpec& min(double lo);          ///< value >= lo
  ParameterSpec& max(double hi);          ///< value <= hi
  ParameterSpec& greaterThan(double lo);  ///< value > lo
  ParameterSpec& lessThan(double hi);     ///< value < hi
  ParameterSpec& range(double lo, double hi) { return min(lo).max(hi); }
  ParameterSpec& choices(std::vector<std::string> options);           ///< for Choice
  ParameterSpec& size(int min_size, int max_size);                    ///< for vectors and lists
  ParameterSpec& schema(std::shared_ptr<const ParameterSchema> sub);  ///< Section(List)
  ParameterSpec& kind(PluginKind k);                                  ///< Plugin(List)
  /// RealVector whose length is k*d, d the pipeline's dimension, for a k in `multiples`
  /// (kMarkersInUse: the number of markers the section uses, its `markers:` list if given,
  /// else every pipeline marker). d is known only when the pipeline is built, so the core
  /// checks it then (checkDimensionLengths), before the plugin's configure(), with the error
  /// at the key: a feature needs no size check of its own.
  ParameterSpec& lengthInDimensions(std::vector<int> multiples = {1});
  static constexpr int kMarkersInUse = -1;
  /// Reals (Real, RealVector) are finite unless the key allows .inf and -.inf with this; .nan
  /// is never a valid number.
  ParameterSpec& allowInfinite();

  const std::string& name() const { return name_; }
  ParameterType type() const { return type_; }
  const std::string& docText() const { return doc_; }
  const std::string& unitText() const { return unit_; }
  bool isRequired() const { return required_; }
  bool isOptional() const { return optional_; }
  const std::optional<Value>& defaultVal() const { return default_; }
  const std::vector<std::string>& choiceList() const { return choices_; }
  std::optional<double> lowerBound() const { return lo_; }
  std::optional<double> upperBound() const { return hi_; }
  bool lowerExclusive() const { return lo_exclusive_; }
  bool upperExclusive() const { return hi_exclusive_; }
  int minSize() const { return min_size_; }
  int maxSize() const { return max_size_; }  ///< -1: unbounded
  const std::shared_ptr<const ParameterSchema>& subSchema() const { return sub_; }
  std::optional<PluginKind> pluginKind() const { return kind_; }
  /// The k of lengthInDimensions(); empty when the length is not tied to the dimension.
  const std::vector<int>& dimensionMultiples() const { return dimension_multiples_; }
  bool infiniteAllowed() const { return infinite_allowed_; }
  /// "real, Pa, > 0, default 10000" — for `softafford plugins NAME`.
  std::string summary() const;

 private:
  std::string name_;
  ParameterType type_;
  std::string doc_;
  std::string unit_;
  bool required_ = false;
  bool optional_ = false;
  std::optional<Value> default_;
  std::optional<double> lo_, hi_;
  bool lo_exclusive_ = false, hi_exclusive_ = false;
  std::vector<std::string> choices_;
  int min_size_ = 0, max_size_ = -1;
  std::shared_ptr<const ParameterSchema> sub_;
  std::optional<PluginKind> kind_;
  std::vector<int> dimension_multiples_;
  bool infinite_allowed_ = false;
};

/// Callback used during validation to validate nested plugin sections (Plugin/PluginList
/// types): given the section's map, it looks the plugin up and validates against its schema.
/// Provided by the core; when absent, nested plugin sections are only checked for `plugin:`.
using NestedPluginValidator =
    std::function<void(Value& section, PluginKind kind, std::vector<Diagnostic>& out)>;

/// An ordered set of parameter specs.
class ParameterSchema {
 public:
  ParameterSpec& add(std::string name, ParameterType type);
  ParameterSpec& boolean(std::string name) { return add(std::move(name), ParameterType::Bool); }
  ParameterSpec& integer(std::string name) { return add(std::move(name), ParameterType::Int); }
  ParameterSpec& real(std::string name) { return add(std::move(name), ParameterType::Real); }
  ParameterSpec& string(std::string name) { return add(std::move(name), ParameterType::String); }
  ParameterSpec& path(std::string name) { return add(std::move(name), ParameterType::Path); }
  /// A choice decoded into an enum: the allowed names come from `table` (choice_table.hpp),
  /// and the plugin reads the value back with table.read(params, name), never by comparing
  /// strings. With `default_value`, the default is that value's name.
  template <typename Enum, std::size_t N>
  ParameterSpec& choice(std::string name, const ChoiceTable<Enum, N>& table) {
    return choice(std::move(name), table.names());
  }
  template <typename Enum, std::size_t N>
  ParameterSpec& choice(std::string name, const ChoiceTable<Enum, N>& table, Enum default_value) {
    return choice(std::move(name), table)
        .defaultValue(Value::string(std::string(table.name(default_value))));
  }
  /// A choice among names kept as text (a choice decoded into an enum uses a ChoiceTable).
  ParameterSpec& choice(std::string name, std::vector<std::string> options);
  /// A real vector of size in [min_size, max_size] (equal for a fixed size).
  ParameterSpec& realVector(std::string name, int min_size, int max_size);
  ParameterSpec& intList(std::string name);
  ParameterSpec& section(std::string name, std::shared_ptr<const ParameterSchema> sub);
  ParameterSpec& sectionList(std::string name, std::shared_ptr<const ParameterSchema> sub);
  ParameterSpec& plugin(std::string name, PluginKind kind);
  ParameterSpec& pluginList(std::string name, PluginKind kind);
  ParameterSpec& nodeSet(std::string name) { return add(std::move(name), ParameterType::NodeSet); }
  ParameterSpec& pointRefs(std::string name) {
    return add(std::move(name), ParameterType::PointRefs);
  }
  ParameterSpec& any(std::string name) { return add(std::move(name), ParameterType::Any); }

  /// Keys that may appear without being parameters (e.g. "plugin" in a plugin section).
  void allowKey(std::string key) { extra_keys_.push_back(std::move(key)); }
  /// Appends `other`'s specs and allowed keys; a key both declare is never resolved silently:
  /// throws std::invalid_argument naming it (`*this` unchanged). In parameter_merge.cpp.
  void merge(const ParameterSchema& other);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const ParameterSpec* find(const std::string& name) const;

  /// Validates `section` (a Map) in place: checks every key and type, fills defaults,
  /// resolves Path values against `base_dir`, converts integers given for reals. Appends one
  /// diagnostic per problem to `out` (never throws for user errors). `plugin` names the
  /// section in messages. Unknown keys get a "did you mean" suggestion.
  void validate(Value& section, const std::string& plugin, std::vector<Diagnostic>& out,
                const std::string& base_dir = {}, const NestedPluginValidator& nested = {}) const;

 private:
  std::vector<ParameterSpec> specs_;
  std::vector<std::string> extra_keys_;
};

/// Checks the lengths declared with lengthInDimensions() in `section` (already validated
/// against `schema`; nested sections too) for the pipeline's `dimension` and `marker_count`,
/// appending one diagnostic per problem ("expected d = 3 numbers, got 2"). Defined in
/// dimension_length.cpp.
void checkDimensionLengths(const ParameterSchema& schema, const Value& section, int dimension,
                           int marker_count, const std::string& plugin,
                           std::vector<Diagnostic>& out);

/// The closest candidate to `word` by edit distance, or "" if none is close enough.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace softafford
