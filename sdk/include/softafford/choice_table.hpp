// Typed choices: the one table that maps a parameter's allowed names to an enum.
//
// A plugin declares the table once and uses it both to declare the parameter (the allowed
// names in `softafford plugins NAME` and in the "expected one of ..." error come from it)
// and to read the validated value back as the enum; it never compares option strings:
//
//   enum class Solver { LocalGlobal, Newton };
//   constexpr auto kSolvers =
//       choiceTable<Solver>({{"local_global", Solver::LocalGlobal}, {"newton", Solver::Newton}});
//   schema.choice("solver", kSolvers, Solver::LocalGlobal).doc("forward solver");
//   ...
//   const Solver solver = kSolvers.read(params, "solver");
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "softafford/config_error.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// One allowed name of a choice and the enum value it stands for.
template <typename Enum>
struct ChoiceOption {
  std::string_view name;
  Enum value;
};

/// The allowed names of a choice parameter, in the order they are listed, with their enum
/// values. Names and values are each expected once (a constexpr table is checked by
/// ChoiceTable's constructor at compile time).
template <typename Enum, std::size_t N>
class ChoiceTable {
 public:
  constexpr explicit ChoiceTable(std::array<ChoiceOption<Enum>, N> options) : options_(options) {
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (options_[i].name == options_[j].name || options_[i].value == options_[j].value)
          throw "ChoiceTable: a name or a value is listed twice";  // a compile error if constexpr
  }

  /// The names, in table order (what ParameterSchema::choice declares).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const ChoiceOption<Enum>& option : options_) out.emplace_back(option.name);
    return out;
  }
  /// The name of `value` ("" if the table lacks it).
  constexpr std::string_view name(Enum value) const {
    for (const ChoiceOption<Enum>& option : options_)
      if (option.value == value) return option.name;
    return {};
  }
  /// The value named `name`, if the table has it.
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const ChoiceOption<Enum>& option : options_)
      if (option.name == name) return option.value;
    return std::nullopt;
  }
  /// The value of the validated choice `section[key]`. Throws ConfigError at the key if it is
  /// absent or not a name of this table (a section not validated against a schema that
  /// declared the key with this table).
  Enum read(const Value& section, const std::string& key, const std::string& plugin = {}) const {
    const Value& v = section.at(key);
    if (v.isString())
      if (const std::optional<Enum> value = find(v.asString())) return *value;
    std::string expected;
    for (const ChoiceOption<Enum>& option : options_)
      expected += (expected.empty() ? "" : ", ") + std::string(option.name);
    throw v.error("expected one of " + expected + "; got " + v.describe(), plugin);
  }
  const std::array<ChoiceOption<Enum>, N>& options() const { return options_; }

 private:
  std::array<ChoiceOption<Enum>, N> options_;
};

/// Builds a ChoiceTable from a braced list, deducing its size:
///   constexpr auto kModes = choiceTable<Mode>({{"dynamic", Mode::Dynamic}, {"static", ...}});
template <typename Enum, std::size_t N>
constexpr ChoiceTable<Enum, N> choiceTable(const ChoiceOption<Enum> (&options)[N]) {
  std::array<ChoiceOption<Enum>, N> table{};
  for (std::size_t i = 0; i < N; ++i) table[i] = options[i];
  return ChoiceTable<Enum, N>(table);
}

}  // namespace softafford
