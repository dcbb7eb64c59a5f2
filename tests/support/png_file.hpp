// Checks on the figures `softafford plot` writes, shared by the plot and affordance tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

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

/// An sRGB colour, 0..255 per channel.
struct Rgb {
  int r = 0, g = 0, b = 0;
};

/// Pixels of `path` within `tolerance` (per channel, 0..255) of each colour, in each cell of a
/// rows x columns grid over the image (row-major: counts[cell][colour]); decoded by
/// matplotlib's PNG reader under /usr/bin/python3 (not by the code that drew it). Empty when
/// the image cannot be read.
inline std::vector<std::vector<long>> colourPixels(const std::string& path,
                                                   const std::vector<Rgb>& colours, int rows,
                                                   int columns, int tolerance = 30) {
  std::ostringstream colour_list;
  for (const Rgb& c : colours) colour_list << "(" << c.r << "," << c.g << "," << c.b << "),";
  const std::string out = path + ".pixels";
  const std::string script =
      "import sys, numpy, matplotlib.image as im\n"
      "a = im.imread(sys.argv[1])[:, :, :3] * 255.0\n"
      "h, w = a.shape[:2]\n"
      "R, C, tol = " +
      std::to_string(rows) + ", " + std::to_string(columns) + ", " + std::to_string(tolerance) +
      "\n"
      "colours = [" +
      colour_list.str() +
      "]\n"
      "with open(sys.argv[2], 'w') as f:\n"
      "    for r in range(R):\n"
      "        for c in range(C):\n"
      "            cell = a[r * h // R:(r + 1) * h // R, c * w // C:(c + 1) * w // C]\n"
      "            f.write(' '.join(str(int((numpy.abs(cell - numpy.array(k)) <= tol)"
      ".all(axis=2).sum())) for k in colours) + '\\n')\n";
  const std::string script_path = path + ".pixels.py";
  {
    std::ofstream f(script_path);
    f << script;
  }
  std::vector<std::vector<long>> counts;
  const std::string command =
      "/usr/bin/python3 '" + script_path + "' '" + path + "' '" + out + "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return counts;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<long> cell;
    for (long n; ls >> n;) cell.push_back(n);
    counts.push_back(cell);
  }
  return counts;
}

}  // namespace softafford::test
