// A deliberately small reader for the few elements of the 3D parameters that the client
// needs; it does not validate the rest of the document.
#include "qtm_labels.hpp"

#include <charconv>

namespace softafford::qualisys {
namespace {

constexpr std::size_t kMaxNameLength = 256;

// The text between <tag> and </tag> starting the search at `from`, within [from, end).
std::optional<std::string_view> element(std::string_view xml, std::string_view tag,
                                        std::size_t& from, std::size_t end) {
  const std::string open = "<" + std::string(tag) + ">";
  const std::string close = "</" + std::string(tag) + ">";
  const std::size_t a = xml.find(open, from);
  if (a == std::string_view::npos || a >= end) return std::nullopt;
  const std::size_t b = xml.find(close, a + open.size());
  if (b == std::string_view::npos || b + close.size() > end) return std::nullopt;
  from = b + close.size();
  return xml.substr(a + open.size(), b - a - open.size());
}

std::optional<std::string> decode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static const std::pair<std::string_view, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool known = false;
    for (const auto& [name, ch] : entities) {
      if (s.substr(i, name.size()) == name) {
        out += ch;
        i += name.size() - 1;
        known = true;
        break;
      }
    }
    if (!known) return std::nullopt;
  }
  // Trim surrounding whitespace (pretty-printed XML).
  const auto first = out.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return std::string();
  return out.substr(first, out.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::optional<std::vector<std::string>> parse3DLabels(std::string_view xml, std::string& error,
                                                      std::size_t max_labels) {
  const std::size_t a = xml.find("<The_3D>");
  const std::size_t b = a == std::string_view::npos ? a : xml.find("</The_3D>", a);
  if (a == std::string_view::npos || b == std::string_view::npos) {
    error = "the 3D parameters have no <The_3D> element";
    return std::nullopt;
  }
  std::optional<std::size_t> declared;
  std::size_t pos = a;
  if (auto count = element(xml, "Labels", pos, b)) {
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(count->data(), count->data() + count->size(), n);
    if (ec != std::errc() || end != count->data() + count->size()) {
      error = "<Labels> is not a count: '" + std::string(count->substr(0, 40)) + "'";
      return std::nullopt;
    }
    declared = n;
  }
  std::vector<std::string> labels;
  pos = a;
  while (auto label = element(xml, "Label", pos, b)) {
    if (labels.size() >= max_labels) {
      error = "more than " + std::to_string(max_labels) + " labels";
      return std::nullopt;
    }
    std::size_t inner = 0;
    auto name = element(*label, "Name", inner, label->size());
    if (!name) {
      error = "<Label> " + std::to_string(labels.size()) + " has no <Name>";
      return std::nullopt;
    }
    auto text = name->size() <= kMaxNameLength ? decode(*name) : std::nullopt;
    if (!text) {
      error = "<Label> " + std::to_string(labels.size()) +
              " has a name longer than 256 characters or an unknown entity";
      return std::nullopt;
    }
    labels.push_back(*text);
  }
  if (declared && *declared != labels.size()) {
    error = "<Labels> says " + std::to_string(*declared) + " but " + std::to_string(labels.size()) +
            " <Label> elements follow";
    return std::nullopt;
  }
  return labels;
}

}  // namespace softafford::qualisys
