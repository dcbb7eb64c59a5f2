#include "run_directories.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli_runner.hpp"

namespace softafford::test {

std::string shortPretensionRun(int seed, int steps, std::string& error) {
  const std::string dir = freshDir("run-seed" + std::to_string(seed));
  const CliResult r =
      runCli({"run", PROJECT_CONFIG_DIR "/paper/pretension_jt.yaml", "--out", dir, "--set",
              "max_steps=" + std::to_string(steps), "--set", "seed=" + std::to_string(seed)},
             300);
  // Stopped at max_steps long before the task is achieved: exit status 1.
  if (r.status != 1 || !std::filesystem::exists(dir + "/summary.json")) {
    error = "run exited " + std::to_string(r.status) + ": " + r.err;
    return {};
  }
  return dir;
}

std::string writtenRun(const std::string& name, const std::string& controller,
                       std::optional<double> tracking_error_mean, double final_loss, int rows) {
  const std::string dir = freshDir(name) + "/" + name;
  std::filesystem::create_directories(dir);
  char number[64];
  std::string summary =
      "{\n  \"name\": \"" + name + "\",\n  \"plugins\": {\"controller\": \"" + controller +
      "\"},\n  \"converged\": true,\n" +
      "  \"stop_reason\": \"feature_error_below\",\n  \"steps\": " + std::to_string(rows) + ",\n";
  std::snprintf(number, sizeof(number), "%.17g", final_loss);
  summary += std::string("  \"final_loss\": ") + number + ",\n  \"max_strain\": 1.25,\n" +
             "  \"strain_measure\": \"area_ratio\",\n";
  if (tracking_error_mean) {
    std::snprintf(number, sizeof(number), "%.17g", *tracking_error_mean);
    summary += std::string("  \"tracking_error_mean\": ") + number +
               ",\n  \"tracking_error_steps\": " + std::to_string(rows - 1) + ",\n";
  }
  summary +=
      "  \"timing_ms\": {\"control\": {\"mean\": 0.5, \"p50\": 0.4, \"p95\": 0.9, "
      "\"max\": 1.2}}\n}\n";
  writeFile(dir + "/summary.json", summary);
  writeFile(dir + "/config.resolved.yaml",
            "name: " + name + "\ncontroller:\n  plugin: " + controller +
                "\nlimits:\n  max_action_norm: 0.0002\n  strain_limit:\n    measure: area_ratio\n"
                "    min: 0.0\n    max: 1.4\n");
  std::string log = "step,t,loss,max_strain,";
  if (tracking_error_mean) log += "tracking_error,";
  log += "action0_x,action0_y,action1_x,action1_y\n";
  for (int k = 0; k < rows; ++k) {
    std::snprintf(number, sizeof(number), "%d,%.2f,%.6g,%.6f,", k, 0.01 * k,
                  1e-5 * std::exp(-0.1 * k), 1.0 + 0.4 * (1.0 - std::exp(-0.05 * k)));
    log += number;
    if (tracking_error_mean) {
      if (k > 0) {
        std::snprintf(number, sizeof(number), "%.6g",
                      *tracking_error_mean * (1.0 + 0.1 * std::sin(k)));
        log += number;
      }
      log += ",";  // no prediction before the first step: empty
    }
    std::snprintf(number, sizeof(number), "%.6g,%.6g,%.6g,%.6g\n", 2e-4 * std::cos(0.1 * k), 1e-4,
                  -1e-4 * std::exp(-0.05 * k), 5e-5);
    log += number;
  }
  writeFile(dir + "/log.csv", log);
  return dir;
}

}  // namespace softafford::test
