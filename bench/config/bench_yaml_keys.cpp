// Loading a YAML map of N keys (parseYamlString): linear in N since duplicate keys are found
// with a hash set. Also yaml-cpp's own event parse of the same text, the floor of the loader.
//   build/bin/bench_yaml_keys --benchmark_filter=Keys
#include <benchmark/benchmark.h>

#include <string>

#include "yaml_document.hpp"
#include "yaml_syntax_only.hpp"
#include "yaml_value.hpp"

namespace {

std::string manyKeys(std::int64_t n) {
  std::string text;
  for (std::int64_t i = 0; i < n; ++i)
    text += "key" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  return text;
}

void LoadMapWithKeys(benchmark::State& state) {
  const std::string text = manyKeys(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(softafford::core::parseYamlString(text, "keys.yaml"));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(LoadMapWithKeys)
    ->RangeMultiplier(4)
    ->Range(6250, 100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

void YamlCppEventsOnlyKeys(benchmark::State& state) {
  const std::string text = manyKeys(state.range(0));
  for (auto _ : state) {
    softafford::core::YamlSyntaxOnly ignore;
    softafford::core::parseOneDocument(text, ignore);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(YamlCppEventsOnlyKeys)
    ->RangeMultiplier(4)
    ->Range(6250, 100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

}  // namespace
