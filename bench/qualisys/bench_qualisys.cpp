// Benchmarks of the qualisys sensor: packet parsing, latest() under streaming, and the
// frames per second received from the fake QTM server at a requested rate.
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "fake_qtm.hpp"
#include "qtm_packet.hpp"
#include "qualisys_schema.hpp"
#include "qualisys_source.hpp"
#include "yaml_value.hpp"

namespace softafford::qualisys {
namespace {

fakes::FakeQtmOptions options(int markers) {
  fakes::FakeQtmOptions o;
  for (int i = 0; i < markers; ++i) {
    o.labels.push_back("m" + std::to_string(i));
    o.positions_mm.push_back({float(i), 2.f * float(i), 3.f});
  }
  o.event_before_replies = false;
  o.split_headers = false;
  return o;
}

std::unique_ptr<QualisysSource> source(int port, int frequency) {
  Value root = core::parseYamlString(
      "s:\n  port: " + std::to_string(port) +
          "\n  labels: [m0, m1, m2, m3]\n  frequency: " + std::to_string(frequency) + "\n",
      "bench.yaml");
  std::vector<Diagnostic> out;
  qualisysSchema()->validate(*root.find("s"), "qualisys", out);
  auto s = std::make_unique<QualisysSource>(root.at("s"), PluginContext{});
  s->configureMarkers(3, Vector::Zero(12));
  return s;
}

void BM_ParseDataPacket(benchmark::State& state) {
  std::vector<std::array<float, 3>> markers(static_cast<std::size_t>(state.range(0)),
                                            {1.f, 2.f, 3.f});
  const auto packet = fakes::qtmData3D(1, 0, markers);
  DataFrame frame;
  for (auto _ : state) benchmark::DoNotOptimize(parseDataPacket(packet, frame));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * packet.size()));
}
BENCHMARK(BM_ParseDataPacket)->Arg(4)->Arg(100);

void BM_LatestWhileStreaming(benchmark::State& state) {
  fakes::FakeQtm fake(options(4));
  auto s = source(fake.port(), 1000);
  s->start();
  for (auto _ : state) benchmark::DoNotOptimize(s->latest(0.0));
  s->stop();
}
BENCHMARK(BM_LatestWhileStreaming);

// Frames received per second of wall time at a requested rate (1 s of streaming).
void BM_FramesPerSecond(benchmark::State& state) {
  for (auto _ : state) {
    fakes::FakeQtm fake(options(4));
    auto s = source(fake.port(), static_cast<int>(state.range(0)));
    s->start();
    const auto f0 = s->stats().frames;
    const auto t0 = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["frames_per_s"] = double(s->stats().frames - f0) / seconds;
    state.counters["rejected"] = double(s->stats().rejected);
    s->stop();
  }
}
BENCHMARK(BM_FramesPerSecond)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace softafford::qualisys
