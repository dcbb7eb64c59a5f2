// ParameterSchema: declaration and one-pass validation of a parameter section.
#include "softafford/parameter_schema.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "schema_detail.hpp"
#include "softafford/plugin_kind.hpp"

namespace softafford {

using namespace schema_detail;

ParameterSpec& ParameterSchema::add(std::string name, ParameterType type) {
  if (find(name) != nullptr)
    throw std::invalid_argument("ParameterSchema: parameter '" + name + "' declared twice");
  specs_.emplace_back(std::move(name), type);
  return specs_.back();
}

ParameterSpec& ParameterSchema::choice(std::string name, std::vector<std::string> options) {
  return add(std::move(name), ParameterType::Choice).choices(std::move(options));
}

ParameterSpec& ParameterSchema::realVector(std::string name, int min_size, int max_size) {
  return add(std::move(name), ParameterType::RealVector).size(min_size, max_size);
}

ParameterSpec& ParameterSchema::intList(std::string name) {
  return add(std::move(name), ParameterType::IntList);
}

ParameterSpec& ParameterSchema::section(std::string name,
                                        std::shared_ptr<const ParameterSchema> sub) {
  return add(std::move(name), ParameterType::Section).schema(std::move(sub));
}

ParameterSpec& ParameterSchema::sectionList(std::string name,
                                            std::shared_ptr<const ParameterSchema> sub) {
  return add(std::move(name), ParameterType::SectionList).schema(std::move(sub));
}

ParameterSpec& ParameterSchema::plugin(std::string name, PluginKind kind) {
  return add(std::move(name), ParameterType::Plugin).kind(kind);
}

ParameterSpec& ParameterSchema::pluginList(std::string name, PluginKind kind) {
  return add(std::move(name), ParameterType::PluginList).kind(kind);
}

const ParameterSpec* ParameterSchema::find(const std::string& name) const {
  for (const ParameterSpec& spec : specs_)
    if (spec.name() == name) return &spec;
  return nullptr;
}

namespace {

std::string unitNote(const ParameterSpec& spec) {
  return spec.unitText().empty() ? "" : " (" + spec.unitText() + ")";
}

/// Reports `v` (a number) if it violates the spec's bounds; NaN violates every bound.
void checkBounds(const ParameterSpec& spec, const Value& v, const Context& ctx) {
  const double x = v.asReal();
  bool ok = true;
  if (const auto lo = spec.lowerBound()) ok = ok && (spec.lowerExclusive() ? x > *lo : x >= *lo);
  if (const auto hi = spec.upperBound()) ok = ok && (spec.upperExclusive() ? x < *hi : x <= *hi);
  if (!ok) ctx.report(v, "expected " + boundsPhrase(spec) + ", got " + v.describe());
}

bool checkSize(const ParameterSpec& spec, const Value& list, const std::string& noun,
               const Context& ctx) {
  const int count = static_cast<int>(list.asList().size());
  if (count >= spec.minSize() && (spec.maxSize() < 0 || count <= spec.maxSize())) return true;
  ctx.report(list, "expected " + countPhrase(spec.minSize(), spec.maxSize(), noun) + ", got " +
                       std::to_string(count));
  return false;
}

/// A single item where a list is expected becomes a list of one (for IntList/RealVector).
void wrapInList(Value& v) {
  Value item = v;
  replaceKeepingOrigin(v, Value::list({std::move(item)}));
}

void checkPath(Value& v, const Context& ctx) {
  if (!v.isString() || v.asString().empty()) {
    ctx.report(v, "expected a file path (non-empty string), got " + given(v));
    return;
  }
  const std::filesystem::path path(v.asString());
  if (path.is_relative() && !ctx.base_dir.empty()) {
    const std::string joined = (std::filesystem::path(ctx.base_dir) / path).lexically_normal();
    replaceKeepingOrigin(v, Value::string(joined));
  }
}

void checkPluginSection(const ParameterSpec& spec, Value& v, const Context& ctx) {
  const std::string kind = spec.pluginKind() ? pluginKindName(*spec.pluginKind()) : "any";
  if (!v.isMap()) {
    ctx.report(v, "expected a " + kind + " plugin section {plugin: NAME, ...}, got " + given(v));
    return;
  }
  const Value* name = v.find("plugin");
  if (name == nullptr) {
    ctx.reportMissing(v, "plugin",
                      "missing required key 'plugin' (the name of the " + kind + " plugin to use)");
    return;
  }
  if (!name->isString() || name->asString().empty()) {
    ctx.report(*name, "expected a plugin name (string), got " + given(*name));
    return;
  }
  if (ctx.nested && spec.pluginKind()) ctx.nested(v, *spec.pluginKind(), ctx.out);
}

void checkValue(const ParameterSpec& spec, Value& v, const Context& ctx);

void checkList(const ParameterSpec& spec, Value& v, const Context& ctx, const std::string& what,
               void (*each)(const ParameterSpec&, Value&, const Context&)) {
  if (v.isNull()) replaceKeepingOrigin(v, Value::list());
  if (!v.isList()) {
    ctx.report(v, "expected a list of " + what + ", got " + given(v));
    return;
  }
  if (!checkSize(spec, v, what, ctx)) return;
  for (Value& item : v.asList()) each(spec, item, ctx);
}

void checkSection(const ParameterSpec& spec, Value& v, const Context& ctx) {
  if (v.isNull()) replaceKeepingOrigin(v, Value::map());
  if (spec.subSchema()) {
    spec.subSchema()->validate(v, ctx.plugin, ctx.out, ctx.base_dir, ctx.nested);
  } else if (!v.isMap()) {
    ctx.report(v, "expected a map, got " + given(v));
  }
}

void checkInt(const ParameterSpec& spec, Value& v, const Context& ctx) {
  if (!v.isInt()) {
    ctx.report(v, "expected an integer" + unitNote(spec) + ", got " + given(v));
    return;
  }
  checkBounds(spec, v, ctx);
}

void checkValue(const ParameterSpec& spec, Value& v, const Context& ctx) {
  switch (spec.type()) {
    case ParameterType::Bool:
      if (!v.isBool()) ctx.report(v, "expected true or false, got " + given(v));
      return;
    case ParameterType::Int:
      checkInt(spec, v, ctx);
      return;
    case ParameterType::Real:
      if (!v.isNumber() || std::isnan(v.asReal())) {
        ctx.report(v, "expected a real number" + unitNote(spec) + ", got " + given(v));
        return;
      }
      if (std::isinf(v.asReal()) && !spec.infiniteAllowed()) {
        ctx.report(v, "expected a finite real number" + unitNote(spec) + ", got " + v.describe());
        return;
      }
      checkBounds(spec, v, ctx);  // before the conversion: messages show the number as written
      if (v.isInt()) replaceKeepingOrigin(v, Value::real(static_cast<double>(v.asInt())));
      return;
    case ParameterType::String:
      if (!v.isString()) ctx.report(v, "expected a string, got " + given(v));
      return;
    case ParameterType::Choice: {
      const auto& options = spec.choiceList();
      const std::string expected = "expected one of " + joinWords(options) + "; got ";
      if (!v.isString()) {
        ctx.report(v, expected + given(v));
      } else if (std::find(options.begin(), options.end(), v.asString()) == options.end()) {
        const std::string suggestion = closestMatch(v.asString(), options);
        ctx.report(v, expected + "'" + v.asString() + "'" +
                          (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
      }
      return;
    }
    case ParameterType::Path:
      checkPath(v, ctx);
      return;
    case ParameterType::RealVector:
      if (v.isNumber() && spec.minSize() <= 1 && spec.maxSize() != 0) wrapInList(v);
      checkNumberVector(
          v, spec.minSize(), spec.maxSize(), spec.unitText(), ctx,
          [&](const Value& item) { checkBounds(spec, item, ctx); }, spec.infiniteAllowed());
      return;
    case ParameterType::IntList:
      if (v.isInt()) wrapInList(v);
      if (!v.isList()) {
        ctx.report(v, "expected a list of integers, got " + given(v));
      } else if (checkSize(spec, v, "integers", ctx)) {
        for (Value& item : v.asList()) checkInt(spec, item, ctx);
      }
      return;
    case ParameterType::Section:
      checkSection(spec, v, ctx);
      return;
    case ParameterType::SectionList:
      checkList(spec, v, ctx, "sections", checkSection);
      return;
    case ParameterType::Plugin:
      checkPluginSection(spec, v, ctx);
      return;
    case ParameterType::PluginList:
      checkList(spec, v, ctx, "plugin sections", checkPluginSection);
      return;
    case ParameterType::NodeSet:
      checkNodeSet(v, ctx);
      return;
    case ParameterType::PointRefs:
      checkPointRefs(v, ctx);
      return;
    case ParameterType::Any:
      return;
  }
}

/// "(real vector of 2 to 3, m: edge lengths)" for a missing-key message.
std::string describeSpec(const ParameterSpec& spec) {
  std::string text = typePhrase(spec);
  if (!spec.unitText().empty()) text += ", " + spec.unitText();
  const std::string bounds = boundsPhrase(spec);
  if (!bounds.empty()) text += ", " + bounds;
  if (!spec.docText().empty()) text += ": " + spec.docText();
  return "(" + text + ")";
}

void setFileRecursively(Value& v, const std::string& file) {
  v.setLocation({file, 0, 0});
  if (v.isList()) {
    for (Value& item : v.asList()) setFileRecursively(item, file);
  } else if (v.isMap()) {
    for (auto& [key, child] : v.asMap()) setFileRecursively(child, file);
  }
}

}  // namespace

void ParameterSchema::validate(Value& section, const std::string& plugin,
                               std::vector<Diagnostic>& out, const std::string& base_dir,
                               const NestedPluginValidator& nested) const {
  const Context ctx{plugin, out, base_dir, nested};
  if (section.isNull()) replaceKeepingOrigin(section, Value::map());  // `name:` with nothing
  if (!section.isMap()) {
    ctx.report(section, "expected a map of parameters, got " + given(section));
    return;
  }

  std::vector<std::string> declared;
  for (const ParameterSpec& spec : specs_) declared.push_back(spec.name());
  std::vector<std::string> accepted = declared;
  accepted.insert(accepted.end(), extra_keys_.begin(), extra_keys_.end());
  Value unknown = Value::map({}, section.location());
  unknown.setPath(section.path());
  for (const auto& [key, child] : section.asMap()) {
    if (std::find(accepted.begin(), accepted.end(), key) == accepted.end())
      unknown.asMap().emplace_back(key, child);
  }
  reportUnknownKeys(unknown, declared, "", ctx);

  // Defaults are checked too (an ill-declared default shows up), but never joined to base_dir:
  // a plugin's default path is relative to the working directory, not to the user's file.
  const std::string no_base;
  const Context default_ctx{plugin, out, no_base, nested};
  for (const ParameterSpec& spec : specs_) {
    if (Value* v = section.find(spec.name())) {
      if (v->isNull() && spec.isOptional() && !spec.defaultVal()) continue;
      checkValue(spec, *v, ctx);
      continue;
    }
    if (spec.isRequired()) {
      ctx.reportMissing(section, spec.name(),
                        "missing required key '" + spec.name() + "' " + describeSpec(spec));
      continue;
    }
    Value inserted;
    if (spec.defaultVal()) {
      inserted = *spec.defaultVal();
      setFileRecursively(inserted, section.location().file);
    } else if (spec.type() == ParameterType::Section && !spec.isOptional()) {
      // An absent section still gets its own defaults; its missing required keys are
      // reported at the enclosing section.
      inserted = Value::map({}, section.location());
    } else {
      continue;  // optional: absent stays absent
    }
    section.set(spec.name(), std::move(inserted));
    Value& filled = *section.find(spec.name());
    checkValue(spec, filled, default_ctx);
    filled.markDefault();  // after the check, which may replace it (an integer made real)
  }
}

}  // namespace softafford
