#include "ur_schema.hpp"

namespace softafford::ur {

std::shared_ptr<const ParameterSchema> urSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->string("host").required().doc("the arm controller's IP address (numeric)");
  s->integer("rtde_port").defaultValue(30004).range(1, 65535).doc("RTDE port");
  s->integer("script_port")
      .defaultValue(30002)
      .range(1, 65535)
      .doc("URScript port (30002 secondary interface; 30001 primary)");
  s->real("frequency")
      .unit("Hz")
      .defaultValue(125.0)
      .range(1, 500)
      .doc("RTDE state rate asked for (capped at 125 Hz on CB3, 500 Hz on e-Series)");
  s->real("connect_timeout")
      .unit("s")
      .defaultValue(2.0)
      .greaterThan(0)
      .max(30)
      .doc("bound on connecting, each handshake reply and the program start");
  s->real("stale_timeout")
      .unit("s")
      .defaultValue(0.2)
      .greaterThan(0)
      .max(5)
      .doc("no valid RTDE state for this long is a fault (lost connection)");
  s->real("watchdog")
      .unit("s")
      .defaultValue(0.1)
      .min(0.004)
      .max(1.0)
      .doc("the URScript program stops the arm when no command arrives for this long");
  s->real("rest_tolerance")
      .unit("m")
      .defaultValue(0.005)
      .greaterThan(0)
      .doc("at start the TCP must be this close to the contact's rest position (base frame)");

  auto transform = std::make_shared<ParameterSchema>();
  transform->realVector("rotation", 9, 9)
      .required()
      .doc("R, row-major 3x3 (proper rotation): base = R * tissue + t");
  transform->realVector("translation", 3, 3).unit("m").required().doc("t, base frame");
  s->section("tissue_to_base", transform).required().doc("rigid transform tissue -> arm base");

  auto plane = std::make_shared<ParameterSchema>();
  plane->realVector("origin", 3, 3)
      .unit("m")
      .defaultValue(std::vector<double>{0, 0, 0})
      .doc("tissue-frame point of 2D (0, 0)");
  plane->realVector("x_axis", 3, 3)
      .defaultValue(std::vector<double>{1, 0, 0})
      .doc("tissue-frame direction of 2D u (unit)");
  plane->realVector("y_axis", 3, 3)
      .defaultValue(std::vector<double>{0, 1, 0})
      .doc("tissue-frame direction of 2D v (unit, orthogonal to x_axis)");
  s->section("plane", plane)
      .defaultValue(Value::map())
      .doc("2D pipelines: the tissue-frame plane their points lie in (default z = 0)");

  auto limits = std::make_shared<ParameterSchema>();
  limits->real("max_step")
      .unit("m")
      .defaultValue(0.001)
      .greaterThan(0)
      .doc("largest target change in one control step");
  limits->real("max_speed")
      .unit("m/s")
      .defaultValue(0.1)
      .greaterThan(0)
      .doc("largest target change / dt");
  limits->real("max_acceleration")
      .unit("m/s^2")
      .defaultValue(10.0)
      .greaterThan(0)
      .doc("largest change of that speed / dt");
  limits->realVector("workspace_min", 3, 3)
      .unit("m")
      .required()
      .doc("workspace box corner, base frame");
  limits->realVector("workspace_max", 3, 3)
      .unit("m")
      .required()
      .doc("workspace box corner, base frame");
  s->section("limits", limits)
      .required()
      .doc("the driver refuses (actuator fault) any command outside these");

  auto servo = std::make_shared<ParameterSchema>();
  servo->real("time")
      .unit("s")
      .defaultValue(0.008)
      .range(0.002, 0.1)
      .doc("servoj t: one controller cycle (0.008 CB3, 0.002 e-Series)");
  servo->real("lookahead")
      .unit("s")
      .defaultValue(0.1)
      .range(0.03, 0.2)
      .doc("servoj lookahead_time");
  servo->real("gain").defaultValue(300).range(100, 2000).doc("servoj gain");
  servo->real("stop_deceleration")
      .unit("m/s^2")
      .defaultValue(1.0)
      .greaterThan(0)
      .doc("stopl deceleration when the program stops");
  s->section("servo", servo).defaultValue(Value::map()).doc("URScript servo parameters");
  return s;
}

}  // namespace softafford::ur
