#include "schema_detail.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace softafford {
namespace {

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
/// adjacent characters ("gian" -> "gain") each count as one edit.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.empty()) return {};
  // Allow about one typo per three characters, at most three (case differences are free).
  const std::size_t allowed = std::clamp<std::size_t>(word.size() / 3, 1, 3);
  const std::string lowered = lowercase(word);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = editDistance(lowered, lowercase(candidate));
    // A suggestion must keep part of the word: "ab" is no suggestion for "xy".
    if (d < best_distance && d < std::max(word.size(), candidate.size())) {
      best = candidate;
      best_distance = d;
    }
  }
  if (!best.empty() || word.size() < 3) return best;
  // A whole word of one compound key: "factor" for "target_factor", "modulus" for
  // "youngs_modulus" (only if exactly one candidate has it).
  for (const std::string& candidate : candidates) {
    const std::string lowered_candidate = lowercase(candidate);
    std::size_t start = 0;
    bool has_word = false;
    while (start <= lowered_candidate.size() && !has_word) {
      const std::size_t end =
          std::min(lowered_candidate.find('_', start), lowered_candidate.size());
      has_word = end - start == lowered.size() &&
                 lowered_candidate.compare(start, end - start, lowered) == 0;
      start = end + 1;
    }
    if (!has_word || candidate.find('_') == std::string::npos) continue;
    if (!best.empty()) return {};  // ambiguous
    best = candidate;
  }
  return best;
}

namespace schema_detail {

std::string formatNumber(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);  // shortest exact
  return std::string(buffer, result.ptr);
}

std::string given(const Value& v) {
  if (v.isNull()) return "null";
  if (v.isList() && v.asList().empty()) return "an empty list";
  if (v.isMap() && v.asMap().empty()) return "an empty map";
  return std::string(Value::typeName(v.type())) + " " + v.describe();
}

std::string joinWords(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += separator;
    out += w;
  }
  return out;
}

void replaceKeepingOrigin(Value& v, Value replacement) {
  replacement.setLocation(v.location());
  replacement.setKeyLocation(v.keyLocation());
  replacement.assignPaths(v.path());
  if (v.isDefault()) replacement.markDefault();  // a default stays one when re-validated
  v = std::move(replacement);
}

std::string countPhrase(int min_size, int max_size, const std::string& noun) {
  const std::string suffix = noun.empty() ? "" : " " + noun;
  if (max_size < 0) return min_size > 0 ? "at least " + std::to_string(min_size) + suffix : noun;
  if (min_size == max_size) return std::to_string(min_size) + suffix;
  if (min_size <= 0) return "at most " + std::to_string(max_size) + suffix;
  return std::to_string(min_size) + " to " + std::to_string(max_size) + suffix;
}

bool checkNumberVector(Value& v, int min_size, int max_size, const std::string& unit,
                       const Context& ctx, const std::function<void(const Value&)>& each,
                       bool allow_infinite) {
  const std::string unit_note = unit.empty() ? "" : " (" + unit + ")";
  if (!v.isList()) {
    ctx.report(v, "expected a list of " + countPhrase(min_size, max_size, "numbers") + unit_note +
                      ", got " + given(v));
    return false;
  }
  auto& items = v.asList();
  const int count = static_cast<int>(items.size());
  if (count < min_size || (max_size >= 0 && count > max_size)) {
    ctx.report(v, "expected " + countPhrase(min_size, max_size, "numbers") + ", got " +
                      std::to_string(count));
    return false;
  }
  bool ok = true;
  for (Value& item : items) {
    if (!item.isNumber() || std::isnan(item.asReal())) {
      ctx.report(item, "expected a number" + unit_note + ", got " + given(item));
      ok = false;
      continue;
    }
    if (std::isinf(item.asReal()) && !allow_infinite) {
      ctx.report(item, "expected a finite number" + unit_note + ", got " + item.describe());
      ok = false;
      continue;
    }
    if (each) each(item);
    if (item.isInt()) replaceKeepingOrigin(item, Value::real(static_cast<double>(item.asInt())));
  }
  return ok;
}

void reportUnknownKeys(const Value& map, const std::vector<std::string>& valid,
                       const std::string& what, const Context& ctx) {
  for (const auto& [key, child] : map.asMap()) {
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string message = "unknown key '" + abbreviate(key) + "'";
    if (!what.empty()) message += " in " + what;
    const std::string suggestion = closestMatch(key, valid);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    message +=
        valid.empty() ? " (no keys are accepted here)" : " (valid keys: " + joinWords(valid) + ")";
    std::string path = child.path();
    if (path.empty()) path = map.path().empty() ? key : map.path() + "." + key;
    ctx.out.push_back(Diagnostic{child.keyLocation(), path, ctx.plugin, message});
  }
}

}  // namespace schema_detail
}  // namespace softafford
