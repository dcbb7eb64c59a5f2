#include "plugin_registry.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "config_anchor.hpp"

namespace fs = std::filesystem;

namespace softafford::core {
namespace {

constexpr const char* kPrefix = "softafford_";
constexpr const char* kSuffix = ".so";

std::vector<std::string> splitPath(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ':'))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

/// "softafford_pd.so" -> "pd"; other files -> "".
std::string pluginNameOfFile(const std::string& filename) {
  const std::string prefix = kPrefix, suffix = kSuffix;
  if (filename.size() <= prefix.size() + suffix.size()) return {};
  if (filename.compare(0, prefix.size(), prefix) != 0) return {};
  if (filename.compare(filename.size() - suffix.size(), suffix.size(), suffix) != 0) return {};
  return filename.substr(prefix.size(), filename.size() - prefix.size() - suffix.size());
}

}  // namespace

PluginRegistry::PluginRegistry(std::vector<std::string> search_path, Logger& logger)
    : search_path_(std::move(search_path)), logger_(logger) {
  context_.logger = &logger_;
  context_.factory = this;
  logger_.info("plugins",
               "search path: " + (search_path_.empty() ? "(empty)" : join(search_path_, ", ")));
}

std::string PluginRegistry::executablePluginDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / SOFTAFFORD_PLUGIN_SUBDIR).lexically_normal().string();
}

std::vector<std::string> PluginRegistry::defaultSearchPath(
    const std::vector<std::string>& cli_paths) {
  std::vector<std::string> path;
  for (const auto& entry : cli_paths)
    for (const auto& dir : splitPath(entry)) path.push_back(dir);
  if (const char* env = std::getenv("SOFTAFFORD_PLUGIN_PATH"))
    for (const auto& dir : splitPath(env)) path.push_back(dir);
  const std::string own = executablePluginDir();
  if (!own.empty()) path.push_back(own);
  // Absolute, normalised paths (relative entries are taken from the current directory as
  // given, never implicitly); repeats dropped, keeping the first occurrence (order matters).
  std::vector<std::string> unique;
  for (const auto& entry : path) {
    std::error_code ec;
    fs::path absolute = fs::weakly_canonical(fs::absolute(entry, ec), ec);
    const std::string dir = ec ? entry : absolute.string();
    if (std::find(unique.begin(), unique.end(), dir) == unique.end()) unique.push_back(dir);
  }
  return unique;
}

std::vector<std::string> PluginRegistry::filesNamed(const std::string& name) const {
  std::vector<std::string> files;
  for (const auto& dir : search_path_) {
    fs::path candidate = fs::path(dir) / (kPrefix + name + kSuffix);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) files.push_back(candidate.string());
  }
  return files;
}

std::vector<std::string> PluginRegistry::availableNames() const {
  std::set<std::string> names;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = pluginNameOfFile(it->path().filename().string());
      if (!name.empty() && it->is_regular_file(ec)) names.insert(name);
    }
  }
  return {names.begin(), names.end()};
}

std::string PluginRegistry::misnamedFiles(const std::string& name) const {
  std::string note;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file_name = pluginNameOfFile(it->path().filename().string());
      if (file_name.empty() || file_name == name || !it->is_regular_file(ec)) continue;
      try {
        if (PluginLibrary::open(it->path().string())->name() != name) continue;
      } catch (const PluginLoadError&) {
        continue;  // not loadable at all: `softafford plugins` says why
      }
      note += "; " + it->path().string() + " declares plugin '" + name +
              "' in its descriptor, but a plugin NAME is loaded from the file softafford_NAME.so " +
              "(this file is found as '" + file_name + "'): rename it to " + kPrefix + name +
              kSuffix + " or build it with softafford_add_plugin(" + name + " ...)";
    }
  }
  return note;
}

std::shared_ptr<PluginLibrary> PluginRegistry::load(const std::string& name) {
  if (auto it = loaded_.find(name); it != loaded_.end()) return it->second;
  const auto files = filesNamed(name);
  if (files.empty()) {
    throw PluginLoadError("plugin '" + name + "' not found; searched: " +
                          (search_path_.empty() ? "(no directories)" : join(search_path_, ", ")) +
                          "; available: " + join(availableNames(), ", ") + misnamedFiles(name));
  }
  if (files.size() > 1) {
    throw PluginLoadError("two plugins named '" + name + "': " + join(files, " and ") +
                          "; remove one or reorder the search path");
  }
  auto library = PluginLibrary::open(files.front());
  if (library->name() != name) {
    throw PluginLoadError(files.front() + ": file name says plugin '" + name +
                          "' but its descriptor says '" + library->name() + "'");
  }
  logger_.info("plugins", "loaded " + name + " " + library->descriptor().version + " (" +
                              pluginKindName(library->kind()) + ", SDK " +
                              library->descriptor().sdk_version + ") from " + files.front());
  loaded_[name] = library;
  return library;
}

void PluginRegistry::validateSection(Value& section, PluginKind kind, std::vector<Diagnostic>& out,
                                     const std::string& base_dir, SectionCheck check) {
  const Value* plugin = section.isMap() ? section.find("plugin") : nullptr;
  if (!plugin || !plugin->isString()) {
    out.push_back({section.location(), section.path(), pluginKindName(kind),
                   "expected a plugin section {plugin: NAME, ...}"});
    return;
  }
  const std::string name = plugin->asString();
  std::shared_ptr<PluginLibrary> library;
  try {
    library = load(name);
  } catch (const PluginLoadError& e) {
    std::string message = e.what();
    const std::string guess = closestMatch(name, availableNames());
    if (!guess.empty() && guess != name) message += " (did you mean '" + guess + "'?)";
    out.push_back({plugin->location(), plugin->path(), name, message});
    return;
  }
  if (library->kind() != kind) {
    out.push_back({plugin->location(), plugin->path(), name,
                   std::string("expected a ") + pluginKindName(kind) + " plugin, but '" + name +
                       "' is a " + pluginKindName(library->kind()) + " plugin"});
    return;
  }
  ParameterSchema schema = library->schema();
  if (check) check(schema, section, kind, name, out);
  schema.allowKey("plugin");
  schema.validate(section, name, out, base_dir,
                  [this, &base_dir](Value& nested, PluginKind nested_kind,
                                    std::vector<Diagnostic>& nested_out) {
                    validateSection(nested, nested_kind, nested_out, base_dir);
                  });
}

std::shared_ptr<PluginLibrary> PluginRegistry::libraryFor(const Value& section, PluginKind kind) {
  const Value& plugin = section.at("plugin");
  std::shared_ptr<PluginLibrary> library;
  try {
    library = load(plugin.asString());
  } catch (const PluginLoadError& e) {
    throw plugin.error(e.what());
  }
  if (library->kind() != kind) {
    throw plugin.error(std::string("expected a ") + pluginKindName(kind) + " plugin");
  }
  return library;
}

void PluginRegistry::throwFactoryError(const PluginError& error, const Value& section,
                                       const PluginLibrary& library) {
  if (error.is_config_error && error.diagnostics && !error.diagnostics->empty())
    throw anchoredAt(ConfigError(*error.diagnostics), section);
  throw RuntimeFault(library.name() + ": " + error.message);
}

template <PluginInterface Interface>
std::shared_ptr<Interface> PluginRegistry::createAs(const Value& section) {
  const auto library = libraryFor(section, pluginKindOf<Interface>);
  PluginContext context = context_;
  context.plugin_name = library->name();
  PluginError error;
  auto instance = PluginLibrary::create<Interface>(library, section, context, error);
  if (!instance) throwFactoryError(error, section, *library);
  return instance;
}

#define SOFTAFFORD_DETAIL_REGISTRY_METHOD(INTERFACE, ID, NAME)                        \
  std::shared_ptr<INTERFACE> PluginRegistry::createPlugin(const Value& section,       \
                                                          PluginKindTag<INTERFACE>) { \
    return createAs<INTERFACE>(section);                                              \
  }
SOFTAFFORD_PLUGIN_KINDS(SOFTAFFORD_DETAIL_REGISTRY_METHOD)
#undef SOFTAFFORD_DETAIL_REGISTRY_METHOD

}  // namespace softafford::core
