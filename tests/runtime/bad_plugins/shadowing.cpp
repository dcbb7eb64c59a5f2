// A controller whose schema declares `max_speed`, a key the core owns (limits.max_speed):
// every pipeline naming it is a configuration error at its `plugin:` entry.
#include "softafford/plugin.hpp"

namespace softafford::broken {
namespace {

std::shared_ptr<const ParameterSchema> shadowingSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->real("max_speed")
      .unit("m/s")
      .defaultValue(0.02)
      .doc("its own speed bound: shadows the core's");
  return s;
}

class StillController final : public Controller {
 public:
  StillController(const Value&, const PluginContext&) {}
  bool requiresModel() const override { return false; }
  Vector computeAction(const ControlInput& in) override {
    return Vector::Zero(in.dimension * in.contact_count);
  }
};

}  // namespace
}  // namespace softafford::broken

SOFTAFFORD_PLUGIN(softafford::Controller, softafford::broken::StillController, "shadowing", "0.0.1",
                  "broken on purpose: declares the core's max_speed",
                  softafford::broken::shadowingSchema)
