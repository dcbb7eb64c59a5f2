// Command-line parsing shared by the subcommands.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace softafford::cli {

/// A usage error: printed with the subcommand's help, exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::vector<std::string> positional;
  std::vector<std::string> plugin_paths;    ///< --plugin-path DIR (repeatable)
  std::vector<std::string> overrides;       ///< --set a.b=VALUE (repeatable)
  std::optional<std::string> out_dir;       ///< --out DIR
  std::optional<std::string> against;       ///< --against PLUGIN (check-model)
  int jobs = 1;                             ///< --jobs N (sweep)
  std::vector<std::string> show_sets;       ///< --show-sets N1,N2,... (affordance; repeatable)
  std::optional<std::string> displacement;  ///< --displacement X,Y[,Z] (check-model), m
  bool json = false;                        ///< --json
  bool realtime = false;                    ///< --realtime
  bool verbose = false;                     ///< --verbose
  bool help = false;                        ///< --help / -h
};

/// Parses argv[first..]. `allowed` lists the options the subcommand accepts (e.g.
/// "--out"); anything else is a UsageError naming it.
Arguments parseArguments(int argc, char** argv, int first, const std::vector<std::string>& allowed);

}  // namespace softafford::cli
