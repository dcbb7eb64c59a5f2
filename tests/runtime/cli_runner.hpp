// Runs the softafford CLI from tests and reads what it wrote.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace softafford::test {

struct CliResult {
  int status = -1;       ///< exit status (128 + signal if killed)
  std::string out, err;  ///< stdout, stderr
};

/// Runs `softafford ARGS...` (no shell; arguments passed as is), with a time limit.
CliResult runCli(const std::vector<std::string>& args, int timeout_s = 120);
/// Starts `softafford ARGS...` in the background, stdout and stderr to the given files;
/// returns its pid (for tests that signal it).
int startCli(const std::vector<std::string>& args, const std::string& out_path,
             const std::string& err_path);
/// Waits for `pid` at most `timeout_s` (then SIGKILLs it); its exit status (128 + signal).
int waitCli(int pid, int timeout_s);
/// A fresh empty directory under the test temp dir ($TMPDIR or /tmp). Removed when the test
/// process exits, unless SOFTAFFORD_KEEP_TEST_DIRS is set (to look at a failed test's files).
std::string freshDir(const std::string& name);
std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
/// JSON files are YAML 1.2: parsed with yaml-cpp.
YAML::Node readJson(const std::string& path);
/// Number of lines of a text file.
int lineCount(const std::string& path);

}  // namespace softafford::test
