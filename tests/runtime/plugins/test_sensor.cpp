// Test-only SensorSource for bench-style pipelines: markers at rest with optional dropouts
// (every `drop_every`-th frame marks marker 0 invalid), a stale stream after N frames, and
// an `alternate` x offset (+a on even frames, -a on odd ones) to test target averaging.
#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->integer("stale_after").defaultValue(-1).doc("frames stop after this many (-1: never)");
  s->integer("drop_every").defaultValue(0).min(0).doc("marker 0 invalid every N-th frame");
  s->real("alternate").defaultValue(0.0).unit("m").doc("x offset: +a on even frames, -a on odd");
  return s;
}

class RestSensor final : public SensorSource {
 public:
  RestSensor(const Value& params, const PluginContext&)
      : stale_after_(static_cast<int>(params.getInt("stale_after"))),
        drop_every_(static_cast<int>(params.getInt("drop_every"))),
        alternate_(params.getReal("alternate")) {}
  void configureMarkers(int, const Vector& rest) override { rest_ = rest; }
  std::optional<MarkerFrame> latest(double now) override {
    if (stale_after_ >= 0 && frames_ >= stale_after_) return last_;
    MarkerFrame frame{static_cast<std::uint64_t>(frames_), now, rest_, {}};
    frame.valid.assign(rest_.size() / 2, true);
    for (Index i = 0; i < frame.positions.size(); i += 2)
      frame.positions[i] += frames_ % 2 == 0 ? alternate_ : -alternate_;
    if (drop_every_ > 0 && frames_ % drop_every_ == drop_every_ - 1) {
      frame.valid[0] = false;
      frame.positions.setConstant(1e9);  // garbage where invalid: must never be used
    }
    ++frames_;
    last_ = frame;
    return frame;
  }

 private:
  int stale_after_, drop_every_;
  double alternate_;
  int frames_ = 0;
  Vector rest_;
  std::optional<MarkerFrame> last_;
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::SensorSource, softafford::testing_plugins::RestSensor, "test_sensor",
                  "0.1.0", "test only: markers at rest, dropouts, staleness",
                  softafford::testing_plugins::schema)
