#include "arguments.hpp"

#include <algorithm>

namespace softafford::cli {

Arguments parseArguments(int argc, char** argv, int first,
                         const std::vector<std::string>& allowed) {
  Arguments args;
  auto allowedOption = [&allowed](const std::string& name) {
    return std::find(allowed.begin(), allowed.end(), name) != allowed.end();
  };
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      args.help = true;
      continue;
    }
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--") {
      args.positional.push_back(arg);
      continue;
    }
    std::string name = arg, value;
    bool has_value = false;
    if (auto eq = arg.find('='); eq != std::string::npos && arg.compare(0, 5, "--set") != 0) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      has_value = true;
    }
    if (!allowedOption(name)) throw UsageError("unknown option '" + name + "'");
    auto takeValue = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= argc) throw UsageError("option " + name + " needs a value");
      return argv[++i];
    };
    if (name == "--plugin-path") {
      args.plugin_paths.push_back(takeValue());
    } else if (name == "--set") {
      args.overrides.push_back(takeValue());
    } else if (name == "--out") {
      args.out_dir = takeValue();
    } else if (name == "--jobs") {
      const std::string text = takeValue();
      std::size_t used = 0;
      int jobs = 0;
      try {
        jobs = std::stoi(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || jobs < 1 || jobs > 256)
        throw UsageError("--jobs expects a whole number from 1 to 256, got '" + text + "'");
      args.jobs = jobs;
    } else if (name == "--show-sets") {
      args.show_sets.push_back(takeValue());
    } else if (name == "--against") {
      args.against = takeValue();
    } else if (name == "--displacement") {
      args.displacement = takeValue();
    } else if (name == "--json") {
      args.json = true;
    } else if (name == "--realtime") {
      args.realtime = true;
    } else if (name == "--verbose") {
      args.verbose = true;
    } else {
      throw UsageError("unknown option '" + name + "'");
    }
  }
  return args;
}

}  // namespace softafford::cli
