// What every fuzz target asserts about an error message: it names where (a location prefix)
// and stays short. A violation aborts, which libFuzzer and the replay tests report as a crash.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace softafford::fuzz {

/// Longest diagnostic line accepted (the SDK caps messages at 4096 bytes; a location and a
/// key path come on top).
constexpr std::size_t kMaxMessageLine = 8192;

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz check failed: %s\n%.2000s\n", what, detail.c_str());
  std::abort();
}

/// Every line of `message` starts with `prefix` (e.g. "fuzz.yaml:") and none is longer than
/// kMaxMessageLine.
inline void expectLocated(const std::string& message, const std::string& prefix) {
  std::size_t start = 0;
  while (start <= message.size()) {
    std::size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    const std::string line = message.substr(start, end - start);
    if (line.rfind(prefix, 0) != 0) fail("error without its location", line);
    if (line.size() > kMaxMessageLine) fail("error line too long", line);
    start = end + 1;
  }
}

}  // namespace softafford::fuzz
