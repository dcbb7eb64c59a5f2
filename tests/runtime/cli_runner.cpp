#include "cli_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>

namespace softafford::test {

int startCli(const std::vector<std::string>& args, const std::string& out_path,
             const std::string& err_path) {
  pid_t pid = fork();
  if (pid == 0) {
    int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    std::string exe = SOFTAFFORD_CLI;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int waitCli(int pid, int timeout_s) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  for (;;) {
    pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

CliResult runCli(const std::vector<std::string>& args, int timeout_s) {
  const std::string dir = freshDir("cli");
  const std::string out_path = dir + "/stdout", err_path = dir + "/stderr";
  CliResult result;
  result.status = waitCli(startCli(args, out_path, err_path), timeout_s);
  result.out = readFile(out_path);
  result.err = readFile(err_path);
  return result;
}

namespace {

/// The directories freshDir() made in this process, removed at its exit (a forked CLI child
/// execs or _exits, so it never runs this).
class TestDirectories {
 public:
  void add(const std::filesystem::path& dir) { dirs_.push_back(dir); }
  ~TestDirectories() {
    if (std::getenv("SOFTAFFORD_KEEP_TEST_DIRS") || getpid() != owner_) return;
    std::error_code ignored;
    for (const auto& dir : dirs_) std::filesystem::remove_all(dir, ignored);
  }

 private:
  pid_t owner_ = getpid();
  std::vector<std::filesystem::path> dirs_;
};

}  // namespace

std::string freshDir(const std::string& name) {
  static TestDirectories made;
  static int counter = 0;
  const char* tmp = std::getenv("TMPDIR");
  std::filesystem::path dir =
      std::filesystem::path(tmp ? tmp : "/tmp") / ("softafford-test-" + std::to_string(getpid()) +
                                                   "-" + name + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made.add(dir);
  return dir.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

YAML::Node readJson(const std::string& path) {
  return YAML::LoadFile(path);
}

int lineCount(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace softafford::test
