#include "run_plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "config_anchor.hpp"
#include "softafford/config_error.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace softafford::core {
namespace {

/// Runs argv[0] with argv (no shell), the child's stdout and stderr the caller's; its exit
/// status (128 + signal when killed).
int runProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0)
    throw RuntimeFault("cannot start " + args[0] + ": " + std::strerror(spawn_error));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw RuntimeFault("waiting for " + args[0] + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 3;
}

std::string optionalText(std::optional<double> x) {
  if (!x) return "none";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", *x);
  return buffer;
}

}  // namespace

std::string plotInterpreter() {
  const char* env = std::getenv("SOFTAFFORD_PYTHON");
  return env && *env ? env : "/usr/bin/python3";
}

std::string plotScriptPath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / SOFTAFFORD_DATA_SUBDIR / "plot_runs.py")
      .lexically_normal()
      .string();
}

// The last name of a directory as given: `runs/a`, `runs/a/` and `runs/a/.` all give `a`.
std::string directoryLabel(const std::string& dir) {
  std::string base = fs::path(dir).lexically_normal().filename().string();
  if (base.empty() || base == ".")
    base = fs::path(dir).lexically_normal().parent_path().filename().string();
  return base.empty() ? dir : base;
}

std::string plotLabel(const RunRecord& run) {
  const std::string base = directoryLabel(run.dir);
  return run.controller == "-" ? base : base + " (" + run.controller + ")";
}

int plotRuns(const std::vector<std::string>& run_dirs, const std::string& out_dir) {
  std::vector<RunRecord> runs;
  std::vector<std::string> sweeps, sets;
  std::vector<Diagnostic> errors;
  for (const auto& dir : run_dirs) {
    const fs::path sets_file = fs::path(dir) / "manipulability_sets.json";
    if (fs::exists(sets_file)) sets.push_back(dir);
    if (fs::exists(fs::path(dir) / "ranking.csv") && !fs::exists(fs::path(dir) / "sweep.csv")) {
      if (!fs::exists(sets_file))
        errors.push_back(fileError(sets_file.string(),
                                   "expected the ranking's manipulability sets: not found "
                                   "(`softafford affordance` writes them when its metric has "
                                   "sets, e.g. minkowski)")
                             .diagnostics()
                             .front());
      continue;
    }
    if (fs::exists(fs::path(dir) / "sweep.csv")) {
      sweeps.push_back(dir);
      if (!fs::exists(fs::path(dir) / "summary.json"))
        errors.push_back(fileError((fs::path(dir) / "summary.json").string(),
                                   "expected the sweep's summary.json: not found")
                             .diagnostics()
                             .front());
      continue;
    }
    try {
      runs.push_back(readRunRecord(dir));
      if (!runs.back().has_log)
        throw fileError((fs::path(dir) / "log.csv").string(),
                        "expected log.csv in the run directory: not found (a run with "
                        "`output: {log: false}` writes none)");
    } catch (const ConfigError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!errors.empty()) throw ConfigError(errors);
  if ((!sweeps.empty() || !sets.empty()) && !runs.empty())
    throw fileError(sweeps.empty() ? sets.front() : sweeps.front(),
                    "expected sweep or affordance directories, or run directories, not both");

  const std::string python = plotInterpreter();
  if (access(python.c_str(), X_OK) != 0)
    throw fileError(python,
                    "expected Debian's Python 3 with matplotlib here: not found or not "
                    "executable (apt-get install python3-matplotlib, or "
                    "scripts/install-deps; SOFTAFFORD_PYTHON names another interpreter)");
  const std::string script = plotScriptPath();
  std::error_code ec;
  if (script.empty() || !fs::is_regular_file(script, ec))
    throw fileError(script.empty() ? "plot_runs.py" : script,
                    "expected the plot script installed with the softafford executable: not "
                    "found (reinstall, or run build/bin/softafford from its build tree)");
  fs::create_directories(out_dir, ec);
  if (ec) throw fileError(out_dir, "cannot create the output directory: " + ec.message());

  // -I: isolated mode, no PYTHONPATH or user site-packages of another Python leaking in.
  std::vector<std::string> args = {python, "-I", script, "--out", out_dir};
  for (const auto& sweep : sweeps)
    args.insert(args.end(), {"--sweep", sweep, directoryLabel(sweep)});
  for (const auto& dir : sets)
    args.insert(args.end(), {"--sets", (fs::path(dir) / "manipulability_sets.json").string(),
                             directoryLabel(dir)});
  for (const auto& run : runs) {
    args.insert(args.end(), {"--run", (fs::path(run.dir) / "log.csv").string(), plotLabel(run),
                             optionalText(run.strain_limit), optionalText(run.strain_limit_min),
                             run.strain_measure.empty() ? "area_ratio" : run.strain_measure});
  }
  const int status = runProcess(args);
  if (status == 2)
    throw fileError(python, "cannot draw: the plot script reported the error above (exit 2)");
  if (status != 0)
    throw RuntimeFault("the plot script " + script + " failed with exit status " +
                       std::to_string(status));
  return 0;
}

}  // namespace softafford::core
