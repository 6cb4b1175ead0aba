// The settings structs' defaults equal the Python reference's (the dataclasses and schema
// Settings named beside each check), so a part built from a default struct is the default part.
#include <doctest.h>

#include <cmath>

#include "control/body.hpp"
#include "control/controller.hpp"
#include "control/forces/qp.hpp"
#include "sim/simulation.hpp"

namespace stickinsect {

TEST_CASE("ControllerSettings defaults are ControllerConfig's (control/config.py)") {
  const ControllerSettings settings;
  CHECK(settings.support_legs == SupportRule::stance);  // support_legs = "stance"
  CHECK(settings.support_margin == 2e-3);               // support_margin (m)
  CHECK_FALSE(settings.height_from_feet);               // body_height_reference = "world"
  CHECK_FALSE(settings.nominal_phase_rate);             // phase_rate = "cpg"
  CHECK_FALSE(settings.matched_swing);                  // swing_profile = "thesis"
  CHECK(settings.r == 1.0 / 3.0);                       // r
}

TEST_CASE("QpSettings defaults are QPSettings' (control/forces/qp.py)") {
  const QpSettings settings;
  CHECK_FALSE(settings.mu.has_value());
  CHECK_FALSE(settings.max_normal_force.has_value());
  for (double weight : settings.wrench_weights) CHECK(weight == 1.0);
  CHECK(settings.force_regularisation == 1e-5);
  CHECK(settings.length_scale == 0.02);  // wrench.DEFAULT_LENGTH_SCALE
  CHECK_FALSE(settings.force_scale.has_value());
  CHECK(settings.backend == "osqp");
  CHECK(settings.eps_abs == 1e-7);
  CHECK(settings.eps_rel == 1e-7);
  CHECK(settings.max_iter == 4000);
  CHECK(settings.polishing);
  CHECK_NOTHROW(settings.validate());
}

TEST_CASE("BodyGains defaults are control/body.py's BodyGains") {
  const BodyGains gains;
  CHECK(gains.kp_height == 400.0);
  CHECK(gains.kd_height == 40.0);
  CHECK(gains.ki_height == 2000.0);
  CHECK(gains.kp_attitude == 400.0);
  CHECK(gains.kd_attitude == 40.0);
  CHECK(gains.integral_limit == 2.5e-3);
  CHECK_NOTHROW(gains.validate());
}

TEST_CASE("WalkSettings defaults are SimulationConfig's (sim/config.py)") {
  const WalkSettings settings;
  CHECK(settings.dt == 1e-4);
  CHECK(settings.fall_height == 3e-3);
  CHECK(settings.fall_tilt == std::atan(1.0));  // math.radians(45.0)
  CHECK(settings.push_force == 0.0);
  CHECK_FALSE(settings.ramp);
}

}  // namespace stickinsect
