// Checks on the figures `softafford plot` writes, shared by the plot and affordance tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace softafford::test {

/// A PNG file: the 8-byte signature and more than 1 kB (an empty figure is ~10 kB).
inline ::testing::AssertionResult isPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return ::testing::AssertionFailure() << path << " missing";
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) != 0)
    return ::testing::AssertionFailure() << path << " has no PNG signature";
  if (bytes.size() <= 1024)
    return ::testing::AssertionFailure() << path << " is only " << bytes.size() << " bytes";
  return ::testing::AssertionSuccess();
}

/// Whether Debian's interpreter (the one `softafford plot` runs) has matplotlib.
inline bool haveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

}  // namespace softafford::test
