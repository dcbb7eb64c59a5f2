// Structural equality of two Value trees (type, scalar, map key order), for round-trip tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "softafford/value.hpp"

namespace softafford::config_test {

/// Where `a` and `b` first differ (a path and what differs), nullopt if they are the same tree.
/// Reals compare bit for bit in value and sign (NaN equals NaN).
inline std::optional<std::string> firstDifference(const Value& a, const Value& b,
                                                  const std::string& where) {
  if (a.type() != b.type())
    return where + ": " + Value::typeName(a.type()) + " vs " + Value::typeName(b.type());
  const auto differ = [&]() { return where + ": " + a.describe() + " vs " + b.describe(); };
  switch (a.type()) {
    case Value::Type::Null:
      return std::nullopt;
    case Value::Type::Bool:
      return a.asBool() == b.asBool() ? std::nullopt : std::optional(differ());
    case Value::Type::Int:
      return a.asInt() == b.asInt() ? std::nullopt : std::optional(differ());
    case Value::Type::Real: {
      const double x = a.asReal(), y = b.asReal();
      const bool same =
          std::isnan(x) ? std::isnan(y) : x == y && std::signbit(x) == std::signbit(y);
      return same ? std::nullopt : std::optional(differ());
    }
    case Value::Type::String:
      return a.asString() == b.asString() ? std::nullopt : std::optional(differ());
    case Value::Type::List:
      if (a.asList().size() != b.asList().size()) return where + ": list lengths differ";
      for (std::size_t i = 0; i < a.asList().size(); ++i)
        if (auto d = firstDifference(a.asList()[i], b.asList()[i],
                                     where + "[" + std::to_string(i) + "]"))
          return d;
      return std::nullopt;
    case Value::Type::Map:
      if (a.asMap().size() != b.asMap().size()) return where + ": map sizes differ";
      for (std::size_t i = 0; i < a.asMap().size(); ++i) {
        const auto& [key_a, child_a] = a.asMap()[i];
        const auto& [key_b, child_b] = b.asMap()[i];
        if (key_a != key_b)
          return where + ": key " + Value::string(key_a).describe() + " vs " +
                 Value::string(key_b).describe();
        if (auto d = firstDifference(child_a, child_b, where + "." + key_a)) return d;
      }
      return std::nullopt;
  }
  return std::nullopt;
}

/// EXPECT_TRUE(sameValue(a, b)): a gtest assertion naming the first difference.
inline ::testing::AssertionResult sameValue(const Value& a, const Value& b) {
  if (auto d = firstDifference(a, b, "root")) return ::testing::AssertionFailure() << *d;
  return ::testing::AssertionSuccess();
}

}  // namespace softafford::config_test
