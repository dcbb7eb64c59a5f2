// ParameterSpec: the fluent declaration of one parameter, and its one-line summary.
#include <stdexcept>

#include "schema_detail.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_kind.hpp"

namespace softafford {

using schema_detail::formatNumber;
using schema_detail::joinWords;

const char* parameterTypeName(ParameterType type) {
  switch (type) {
    case ParameterType::Bool:
      return "bool";
    case ParameterType::Int:
      return "integer";
    case ParameterType::Real:
      return "real";
    case ParameterType::String:
      return "string";
    case ParameterType::Choice:
      return "choice";
    case ParameterType::Path:
      return "path";
    case ParameterType::RealVector:
      return "real vector";
    case ParameterType::IntList:
      return "integer list";
    case ParameterType::Section:
      return "section";
    case ParameterType::SectionList:
      return "section list";
    case ParameterType::Plugin:
      return "plugin";
    case ParameterType::PluginList:
      return "plugin list";
    case ParameterType::NodeSet:
      return "node set";
    case ParameterType::PointRefs:
      return "point list";
    case ParameterType::Any:
      return "any";
  }
  return "unknown";
}

ParameterSpec::ParameterSpec(std::string name, ParameterType type)
    : name_(std::move(name)), type_(type) {}

ParameterSpec& ParameterSpec::doc(std::string text) {
  doc_ = std::move(text);
  return *this;
}

ParameterSpec& ParameterSpec::unit(std::string si_unit) {
  unit_ = std::move(si_unit);
  return *this;
}

ParameterSpec& ParameterSpec::required() {
  required_ = true;
  optional_ = false;
  default_.reset();
  return *this;
}

ParameterSpec& ParameterSpec::defaultValue(Value v) {
  default_ = std::move(v);
  required_ = false;
  return *this;
}

ParameterSpec& ParameterSpec::defaultValue(double x) {
  return defaultValue(Value::real(x));
}
ParameterSpec& ParameterSpec::defaultValue(int x) {
  return defaultValue(Value::integer(x));
}
ParameterSpec& ParameterSpec::defaultValue(std::int64_t x) {
  return defaultValue(Value::integer(x));
}
ParameterSpec& ParameterSpec::defaultValue(bool b) {
  return defaultValue(Value::boolean(b));
}
ParameterSpec& ParameterSpec::defaultValue(const char* s) {
  return defaultValue(Value::string(s));
}
ParameterSpec& ParameterSpec::defaultValue(std::vector<double> xs) {
  return defaultValue(Value::reals(xs));
}
ParameterSpec& ParameterSpec::defaultValue(std::vector<int> xs) {
  return defaultValue(Value::integers(std::vector<std::int64_t>(xs.begin(), xs.end())));
}

ParameterSpec& ParameterSpec::optional() {
  optional_ = true;
  required_ = false;
  return *this;
}

ParameterSpec& ParameterSpec::min(double lo) {
  lo_ = lo;
  lo_exclusive_ = false;
  return *this;
}

ParameterSpec& ParameterSpec::max(double hi) {
  hi_ = hi;
  hi_exclusive_ = false;
  return *this;
}

ParameterSpec& ParameterSpec::greaterThan(double lo) {
  lo_ = lo;
  lo_exclusive_ = true;
  return *this;
}

ParameterSpec& ParameterSpec::lessThan(double hi) {
  hi_ = hi;
  hi_exclusive_ = true;
  return *this;
}

ParameterSpec& ParameterSpec::choices(std::vector<std::string> options) {
  choices_ = std::move(options);
  return *this;
}

ParameterSpec& ParameterSpec::size(int min_size, int max_size) {
  if (min_size < 0 || (max_size >= 0 && max_size < min_size))
    throw std::invalid_argument("ParameterSpec::size(" + std::to_string(min_size) + ", " +
                                std::to_string(max_size) + ") for '" + name_ + "'");
  min_size_ = min_size;
  max_size_ = max_size;
  return *this;
}

ParameterSpec& ParameterSpec::schema(std::shared_ptr<const ParameterSchema> sub) {
  sub_ = std::move(sub);
  return *this;
}

ParameterSpec& ParameterSpec::kind(PluginKind k) {
  kind_ = k;
  return *this;
}

ParameterSpec& ParameterSpec::lengthInDimensions(std::vector<int> multiples) {
  for (int k : multiples)
    if (k < 1 && k != kMarkersInUse)
      throw std::invalid_argument("ParameterSpec::lengthInDimensions: multiple " +
                                  std::to_string(k) + " for '" + name_ + "'");
  if (type_ != ParameterType::RealVector || multiples.empty())
    throw std::invalid_argument(
        "ParameterSpec::lengthInDimensions needs a real vector and a "
        "multiple, for '" +
        name_ + "'");
  dimension_multiples_ = std::move(multiples);
  return *this;
}

ParameterSpec& ParameterSpec::allowInfinite() {
  infinite_allowed_ = true;
  return *this;
}

namespace schema_detail {

std::string typePhrase(const ParameterSpec& spec) {
  const std::string kind = spec.pluginKind() ? pluginKindName(*spec.pluginKind()) : "any";
  const bool sized = spec.minSize() > 0 || spec.maxSize() >= 0;
  switch (spec.type()) {
    case ParameterType::Choice:
      return "one of " + joinWords(spec.choiceList());
    case ParameterType::RealVector:
      if (!spec.dimensionMultiples().empty()) return "real vector of " + dimensionPhrase(spec);
      return sized ? "real vector of " + countPhrase(spec.minSize(), spec.maxSize(), "")
                   : "real vector";
    case ParameterType::IntList:
      return sized ? "integer list of " + countPhrase(spec.minSize(), spec.maxSize(), "")
                   : "integer list";
    case ParameterType::SectionList:
      return "list of sections";
    case ParameterType::Plugin:
      return kind + " plugin";
    case ParameterType::PluginList:
      return "list of " + kind + " plugins";
    default:
      return parameterTypeName(spec.type());
  }
}

std::string boundsPhrase(const ParameterSpec& spec) {
  std::vector<std::string> parts;
  if (spec.lowerBound())
    parts.push_back((spec.lowerExclusive() ? "> " : ">= ") + formatNumber(*spec.lowerBound()));
  if (spec.upperBound())
    parts.push_back((spec.upperExclusive() ? "< " : "<= ") + formatNumber(*spec.upperBound()));
  return joinWords(parts, " and ");
}

namespace {
/// A default for `softafford plugins NAME`: numbers compact, strings bare.
std::string renderDefault(const Value& v) {
  switch (v.type()) {
    case Value::Type::Int:
    case Value::Type::Real:
      return formatNumber(v.asReal());
    case Value::Type::String:
      return v.asString().empty() ? "\"\"" : v.asString();
    case Value::Type::List: {
      std::vector<std::string> items;
      for (const Value& item : v.asList()) items.push_back(renderDefault(item));
      return "[" + joinWords(items) + "]";
    }
    default:
      return v.describe();
  }
}
}  // namespace

}  // namespace schema_detail

std::string ParameterSpec::summary() const {
  std::vector<std::string> parts{schema_detail::typePhrase(*this)};
  if (!unit_.empty()) parts.push_back(unit_);
  const std::string bounds = schema_detail::boundsPhrase(*this);
  if (!bounds.empty()) parts.push_back(bounds);
  if (required_) {
    parts.push_back("required");
  } else if (default_) {
    parts.push_back("default " + schema_detail::renderDefault(*default_));
  } else {
    parts.push_back("optional");
  }
  return joinWords(parts);
}

}  // namespace softafford
