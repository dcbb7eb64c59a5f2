// `softafford plugins [NAME] [--json]`: what can be loaded, without constructing anything.
#include <cstdio>

#include "command_support.hpp"
#include "commands.hpp"
#include "core_owned_keys.hpp"
#include "json_writer.hpp"
#include "plugin_registry.hpp"
#include "run_logger.hpp"

namespace softafford::cli {
namespace {

constexpr const char* kPluginsHelp =
    "usage: softafford plugins [NAME] [--json] [--plugin-path DIR]...\n"
    "Without NAME: every loadable plugin with its kind, version and description.\n"
    "With NAME: its parameters, types, units, defaults and docs, and the keys the core reads\n"
    "for a plugin of its kind (they live at the pipeline's top level, e.g. `limits:`).\n";

void listPlugins(core::PluginRegistry& registry, bool json) {
  core::JsonWriter out;
  out.beginObject().key("search_path").beginArray();
  for (const auto& dir : registry.searchPath()) out.value(dir);
  out.endArray().key("plugins").beginArray();
  if (!json) {
    std::printf("search path:\n");
    for (const auto& dir : registry.searchPath()) std::printf("  %s\n", dir.c_str());
    std::printf("plugins:\n");
  }
  int broken = 0;
  for (const auto& name : registry.availableNames()) {
    try {
      auto library = registry.load(name);
      const auto& d = library->descriptor();
      if (json) {
        out.beginObject().field("name", name).field("kind", pluginKindName(library->kind()));
        out.field("version", d.version).field("sdk_version", d.sdk_version);
        out.field("doc", d.doc).field("file", library->path()).endObject();
      } else {
        std::printf("  %-20s %-10s %-8s %s\n", name.c_str(), pluginKindName(library->kind()),
                    d.version, d.doc);
      }
    } catch (const core::PluginLoadError& e) {
      ++broken;
      if (json) {
        out.beginObject().field("name", name).field("error", e.what()).endObject();
      } else {
        std::printf("  %-20s (cannot load: %s)\n", name.c_str(), e.what());
      }
    }
  }
  out.endArray().endObject();
  if (json) std::printf("%s\n", out.str().c_str());
  if (broken > 0) std::fprintf(stderr, "%d plugin file(s) could not be loaded\n", broken);
}

void printSchema(const ParameterSchema& schema, const std::string& indent) {
  for (const auto& spec : schema.specs()) {
    std::printf("%s%-22s %s\n", indent.c_str(), spec.name().c_str(), spec.summary().c_str());
    if (!spec.docText().empty()) std::printf("%s    %s\n", indent.c_str(), spec.docText().c_str());
    if (spec.subSchema()) printSchema(*spec.subSchema(), indent + "    ");
  }
}

/// The keys the core reads for plugins of `kind`, where they live and how the plugin gets them.
void printCoreKeys(PluginKind kind) {
  const auto& keys = core::coreOwnedKeys(kind);
  if (keys.empty()) return;
  std::printf(
      "core keys (read by the core for every %s plugin; they live at the pipeline's top level, "
      "not in this section):\n",
      pluginKindName(kind));
  for (const auto& key : keys) {
    const ParameterSpec* spec = core::pipelineSpec(key.where);
    std::printf("  %-22s %s\n", key.where.c_str(), spec ? spec->summary().c_str() : "");
    if (spec && !spec->docText().empty()) std::printf("      %s\n", spec->docText().c_str());
    std::printf("      the plugin gets it as: %s\n", key.how.c_str());
  }
}

void coreKeysJson(core::JsonWriter& out, PluginKind kind) {
  out.key("core_keys").beginArray();
  for (const auto& key : core::coreOwnedKeys(kind)) {
    const ParameterSpec* spec = core::pipelineSpec(key.where);
    out.beginObject().field("name", key.where).field("formerly_in_section", key.name);
    if (spec) {
      out.field("type", parameterTypeName(spec->type())).field("unit", spec->unitText());
      out.field("summary", spec->summary()).field("doc", spec->docText());
    }
    out.field("plugin_gets", key.how).endObject();
  }
  out.endArray();
}

void describePlugin(core::PluginRegistry& registry, const std::string& name, bool json) {
  auto library = registry.load(name);
  const auto& d = library->descriptor();
  if (json) {
    core::JsonWriter out;
    out.beginObject().field("name", name).field("kind", pluginKindName(library->kind()));
    out.field("version", d.version).field("doc", d.doc).field("file", library->path());
    out.key("parameters").beginArray();
    for (const auto& spec : library->schema().specs()) {
      out.beginObject().field("name", spec.name()).field("type", parameterTypeName(spec.type()));
      out.field("unit", spec.unitText()).field("required", spec.isRequired());
      out.field("summary", spec.summary()).field("doc", spec.docText()).endObject();
    }
    out.endArray();
    coreKeysJson(out, library->kind());
    out.endObject();
    std::printf("%s\n", out.str().c_str());
    return;
  }
  std::printf("%s %s (%s plugin, SDK %s)\n  %s\n  file: %s\nparameters:\n", name.c_str(), d.version,
              pluginKindName(library->kind()), d.sdk_version, d.doc, library->path().c_str());
  printSchema(library->schema(), "  ");
  printCoreKeys(library->kind());
}

}  // namespace

int commandPlugins(int argc, char** argv) {
  return guarded(kPluginsHelp, [&] {
    const Arguments args = parseArguments(argc, argv, 2, {"--json", "--plugin-path", "--verbose"});
    if (args.help) return std::fputs(kPluginsHelp, stdout), 0;
    if (args.positional.size() > 1) throw UsageError("expected at most one plugin NAME");
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(core::PluginRegistry::defaultSearchPath(args.plugin_paths),
                                  logger);
    if (args.positional.empty()) {
      listPlugins(registry, args.json);
    } else {
      describePlugin(registry, args.positional[0], args.json);
    }
    return 0;
  });
}

}  // namespace softafford::cli
