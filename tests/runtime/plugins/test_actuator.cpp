// Test-only Actuator: integrates commands; writes each command and the stop to a file
// (`record`) so tests can check that a fault stopped it.
#include <fstream>
#include <mutex>

#include "softafford/plugin.hpp"

namespace softafford::testing_plugins {
namespace {

std::shared_ptr<const ParameterSchema> schema() {
  auto s = std::make_shared<ParameterSchema>();
  s->string("record").defaultValue("").doc("file to append commands and stops to");
  return s;
}

class RecordingActuator final : public Actuator {
 public:
  RecordingActuator(const Value& params, const PluginContext&)
      : record_(params.getString("record")) {}
  void configureContacts(int, const Vector& rest) override { tools_ = rest; }
  ActuatorStatus command(const Vector& displacement) override {
    tools_ += displacement;
    append("command " + std::to_string(displacement.norm()));
    return {};
  }
  Vector toolPositions() const override { return tools_; }
  void stop() noexcept override {
    try {
      append("stop");
    } catch (...) {
    }
  }

 private:
  void append(const std::string& line) {
    if (record_.empty()) return;
    std::lock_guard<std::mutex> lock(mutex_);  // stop() may come from the watcher thread
    std::ofstream(record_, std::ios::app) << line << "\n";
  }
  std::string record_;
  std::mutex mutex_;
  Vector tools_;
};

}  // namespace
}  // namespace softafford::testing_plugins

SOFTAFFORD_PLUGIN(softafford::Actuator, softafford::testing_plugins::RecordingActuator,
                  "test_actuator", "0.1.0", "test only: records commands and stops",
                  softafford::testing_plugins::schema)
