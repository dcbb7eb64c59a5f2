#include "bench_rig.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "softafford/testing/plugin_loader.hpp"

namespace softafford::fakes {
namespace {

Eigen::Matrix3d rowMajor(const YAML::Node& node) {
  const std::vector<double> r = node.as<std::vector<double>>();
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
}

/// `map[key]` as a 3-vector, or `fallback` when the map or the key is absent.
Eigen::Vector3d vector3(const YAML::Node& map, const char* key, Eigen::Vector3d fallback) {
  if (!map || !map.IsMap() || !map[key]) return fallback;
  const std::vector<double> v = map[key].as<std::vector<double>>();
  return Eigen::Vector3d(v.at(0), v.at(1), v.at(2));
}

}  // namespace

BenchRig::BenchRig(const std::string& config, const std::string& tissue_yaml) {
  const YAML::Node root = YAML::LoadFile(config);
  const YAML::Node mesh = root["model"]["mesh"];
  dimension_ = mesh["generate"].as<std::string>() == "rectangle" ? 2 : 3;
  spacing_ = mesh["spacing"].as<double>();
  const std::vector<int> contacts = root["contacts"].as<std::vector<int>>();
  const std::vector<int> markers = root["markers"].as<std::vector<int>>();
  const int d = dimension_;

  Vector contact_rest(d * static_cast<Index>(contacts.size()));
  for (std::size_t c = 0; c < contacts.size(); ++c)
    contact_rest.segment(d * static_cast<Index>(c), d) = nodePosition(contacts[c]);
  marker_rest_.resize(d * static_cast<Index>(markers.size()));
  for (std::size_t m = 0; m < markers.size(); ++m)
    marker_rest_.segment(d * static_cast<Index>(m), d) = nodePosition(markers[m]);

  // Each arm holds contact `actuator_contacts[i][0]`; its TCP starts on it.
  const YAML::Node assignment = root["actuator_contacts"];
  std::vector<BenchArm> bench_arms;
  Vector arm_rest(d * static_cast<Index>(root["actuators"].size()));
  for (std::size_t i = 0; i < root["actuators"].size(); ++i) {
    const YAML::Node arm = root["actuators"][i];
    const YAML::Node plane = arm["plane"];
    ur::ArmFrame frame(rowMajor(arm["tissue_to_base"]["rotation"]),
                       vector3(arm["tissue_to_base"], "translation", {}), d,
                       vector3(plane, "origin", Eigen::Vector3d::Zero()),
                       vector3(plane, "x_axis", Eigen::Vector3d::UnitX()),
                       vector3(plane, "y_axis", Eigen::Vector3d::UnitY()));
    const int contact = assignment[i][0].as<int>();
    const Vector rest = contact_rest.segment(d * contact, d);
    arm_rest.segment(d * static_cast<Index>(i), d) = rest;
    const Eigen::Vector3d base = frame.pointToBase(rest);
    FakeUrOptions options;
    options.initial_pose = {base[0], base[1], base[2], 0.0, 3.14159, 0.0};
    options.clock = &arm_clock;
    arms.push_back(std::make_unique<FakeUrController>(options));
    bench_arms.push_back({arms.back().get(), frame});
  }

  MocapTransform mocap;
  const YAML::Node sensor = root["sensor"];
  if (sensor["rotation"]) mocap.rotation = rowMajor(sensor["rotation"]);
  mocap.translation = vector3(sensor, "translation", Eigen::Vector3d::Zero());
  FakeQtmOptions qtm_options;
  qtm_options.labels = sensor["labels"].as<std::vector<std::string>>();
  qtm_options.positions_mm.assign(markers.size(), {0.f, 0.f, 0.f});  // the tissue sets them
  qtm = std::make_unique<FakeQtm>(qtm_options);

  const YAML::Node phantom = YAML::LoadFile(tissue_yaml);
  std::ostringstream text;
  text << phantom;
  softafford::testing::PluginLoader plugins;
  plugins.context().dt = root["dt"].as<double>();
  plugins.context().seed = root["seed"] ? root["seed"].as<std::uint64_t>() : 0;
  auto world = plugins.create<SimulatedWorld>(text.str(), "bench_tissue");
  tissue = std::make_unique<BenchTissue>(world, d, arm_rest, marker_rest_, std::move(bench_arms),
                                         *qtm, mocap, root["dt"].as<double>());
}

BenchRig::~BenchRig() {
  tissue.reset();  // stops polling the arms before they go
}

Vector BenchRig::nodePosition(int n) const {
  Vector p = Vector::Zero(dimension_);
  p(0) = spacing_ * (n % 11);
  p(1) = spacing_ * (n / 11);
  return p;
}

std::vector<std::string> BenchRig::loopbackOverrides() const {
  std::vector<std::string> out = {"--set", "sensor.host=127.0.0.1", "--set",
                                  "sensor.port=" + std::to_string(qtm->port())};
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const std::string key = "actuators[" + std::to_string(i) + "].";
    for (const std::string& set :
         {key + "host=127.0.0.1", key + "rtde_port=" + std::to_string(arms[i]->rtdePort()),
          key + "script_port=" + std::to_string(arms[i]->scriptPort())}) {
      out.push_back("--set");
      out.push_back(set);
    }
  }
  return out;
}

}  // namespace softafford::fakes
