// `softafford check-model CONFIG [--out DIR] [--against PLUGIN]`.
#include <cstdio>

#include "command_support.hpp"
#include "commands.hpp"

namespace softafford::cli {

int commandCheckModel(int argc, char** argv) {
  constexpr const char* kHelp =
      "usage: softafford check-model CONFIG [--out DIR] [--against fem] [--set KEY=VALUE]...\n"
      "Checks the pipeline's model: Jacobians vs finite differences, VJP, timings.\n";
  return guarded(kHelp, [&]() -> int {
    const Arguments args = parseArguments(argc, argv, 2,
                                          {"--out", "--against", "--set", "--plugin-path"});
    if (args.help) return std::fputs(kHelp, stdout), 0;
    throw UsageError("check-model is not available yet in this build");
  });
}

}  // namespace softafford::cli
