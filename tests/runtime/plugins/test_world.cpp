// Test-only SimulatedWorld: markers move with the toy linear tissue (with its own gain, a
// model-plant mismatch), plus fault injection: frames stop after `stale_after` steps, the
// actuator reports a fault after `fault_after` commands, and a blocking world step
// (`block_at_step`) that returns only once the core has stopped the actuator and requested
// the interrupt, recording both with CLOCK_MONOTONIC timestamps (`record`).
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include "softafford/interrupt.hpp"
#include "softafford/plugin.hpp"
#include "toy_tissue.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->real("size").unit("m").defaultValue(0.1).greaterThan(0).doc("edge of the index grid");
  s->integer("cells").defaultValue(4).range(1, 50).doc("cells of the index grid");
  s->real("radius").unit("m").defaultValue(0.05).greaterThan(0).doc("influence radius");
  s->real("gain").defaultValue(1.0).greaterThan(0).doc("plant's influence scale");
  s->integer("stale_after").defaultValue(-1).doc("no new frames after this step (-1: never)");
  s->integer("fault_after").defaultValue(-1).doc("actuator fault after N commands (-1: never)");
  s->integer("block_at_step")
      .defaultValue(-1)
      .doc(
          "this world step (0-based) blocks until stop() was called and an interrupt was "
          "requested, then throws Interrupted; after 20 s it gives up (-1: never block)");
  s->string("record").defaultValue("").doc(
      "file to append `EVENT MONOTONIC_NS` lines to: blocked, stop, abort, timeout");
  return s;
}

class ToyWorld final : public SimulatedWorld {
 public:
  ToyWorld(const Value& params, const PluginContext&)
      : grid_(toyGrid(params.getReal("size"), static_cast<int>(params.getInt("cells")))),
        radius_(params.getReal("radius")),
        gain_(params.getReal("gain")),
        stale_after_(static_cast<int>(params.getInt("stale_after"))),
        fault_after_(static_cast<int>(params.getInt("fault_after"))),
        block_at_step_(static_cast<int>(params.getInt("block_at_step"))),
        record_(params.getString("record")) {}

  void configureMarkers(int dimension, const Vector& rest) override {
    if (dimension != 2) throw RuntimeFault("test_world is 2D");
    marker_rest_ = rest;
  }
  void configureContacts(int dimension, const Vector& rest) override {
    if (dimension != 2) throw RuntimeFault("test_world is 2D");
    contact_rest_ = rest;
    tools_ = rest;
  }
  std::optional<MarkerFrame> latest(double now) override {
    if (stale_after_ >= 0 && commands_ > stale_after_) return last_;
    MarkerFrame frame;
    frame.frame = static_cast<std::uint64_t>(commands_);
    frame.timestamp = now;
    frame.positions = marker_rest_;
    const int e = static_cast<int>(marker_rest_.size()) / 2,
              l = static_cast<int>(tools_.size()) / 2;
    for (int i = 0; i < e; ++i)
      for (int j = 0; j < l; ++j)
        frame.positions.segment(2 * i, 2) +=
            gain_ *
            toyInfluence(marker_rest_.segment(2 * i, 2), contact_rest_.segment(2 * j, 2), radius_) *
            (tools_.segment(2 * j, 2) - contact_rest_.segment(2 * j, 2));
    frame.valid.assign(e, true);
    last_ = frame;
    return frame;
  }
  std::optional<Vector> referenceNodePosition(int index) const override {
    if (index < 0 || index >= grid_.nodeCount()) return std::nullopt;
    return grid_.node(index);
  }
  ActuatorStatus command(const Vector& displacement) override {
    ++commands_;
    if (fault_after_ >= 0 && commands_ > fault_after_) {
      faulted_ = true;
      return {false, "injected fault after " + std::to_string(fault_after_) + " commands"};
    }
    tools_ += displacement;
    return {};
  }
  Vector toolPositions() const override { return tools_; }
  ActuatorStatus status() const override { return {!faulted_, faulted_ ? "faulted" : ""}; }
  void stop() noexcept override {
    // Recorded before the flag is set: the blocked step aborts as soon as it sees the flag,
    // and its "abort" must not overtake this "stop" in the record.
    try {
      append("stop");
    } catch (...) {
    }
    stopped_.store(true);
  }
  void advanceTo(double) override {
    if (advances_++ != block_at_step_) return;
    append("blocked");
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < give_up) {
      if (stopped_.load() && interruptRequested()) {
        append("abort");
        throw Interrupted("test_world: blocked step");
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    append("timeout");
  }
  std::optional<WorldStrain> strain(StrainMeasure) const override {
    const double stretch = (tools_ - contact_rest_).norm();
    return WorldStrain{1.0 + stretch, 0.5 * stretch * stretch};
  }

 private:
  Mesh grid_;
  double radius_, gain_;
  int stale_after_, fault_after_;
  int block_at_step_;
  std::string record_;
  int commands_ = 0, advances_ = 0;
  bool faulted_ = false;
  std::atomic<bool> stopped_{false};
  std::mutex record_mutex_;
  Vector marker_rest_, contact_rest_, tools_;
  std::optional<MarkerFrame> last_;

  void append(const char* event) {
    if (record_.empty()) return;
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now().time_since_epoch())
                        .count();
    std::lock_guard<std::mutex> lock(record_mutex_);
    std::ofstream(record_, std::ios::app) << event << " " << ns << "\n";
  }
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::SimulatedWorld, softafford::testing_plugins::ToyWorld, "test_world",
                  "0.1.0", "test only: toy linear world with fault injection",
                  softafford::testing_plugins::schema)
