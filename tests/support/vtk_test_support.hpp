// Reading back the VTK XML files the SDK's writer produces (tests only).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace softafford::test {

/// The numbers of <DataArray ... Name="name" ...> ... </DataArray> (empty if absent).
inline std::vector<double> dataArray(const std::string& text, const std::string& name) {
  const std::size_t tag = text.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const std::size_t begin = text.find('>', tag) + 1;
  const std::size_t end = text.find("</DataArray>", begin);
  std::istringstream numbers(text.substr(begin, end - begin));
  std::vector<double> values;
  for (double x; numbers >> x;) values.push_back(x);
  return values;
}

}  // namespace softafford::test
