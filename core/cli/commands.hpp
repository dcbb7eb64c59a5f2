// The `softafford` subcommands. Each returns the process exit status:
// 0 task achieved / success, 1 ran but task not achieved, 2 configuration or usage error,
// 3 runtime fault.
#pragma once

namespace softafford::cli {

int commandRun(int argc, char** argv);
int commandValidate(int argc, char** argv);
int commandPlugins(int argc, char** argv);
int commandCheckModel(int argc, char** argv);
int commandCompare(int argc, char** argv);
int commandPlot(int argc, char** argv);
int commandAffordance(int argc, char** argv);
int commandSweep(int argc, char** argv);

}  // namespace softafford::cli
