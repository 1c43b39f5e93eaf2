// The HZD controller Gamma_r (paper eq. 5): input-output linearization of the virtual
// constraints y = q_a - hd(theta), u = (LgLf h)^-1 (v - Lf^2 h), v = -kp y - kd ydot, computed with
// the model at the controller's nominal payload. That is the joint torque; the motors are commanded
// that plus the model's nominal joint friction at the measured rates (friction compensation),
// saturated at the actuator limits.
//
// Collocated damping (docs/estimation.md): given the motors' own rates (motor-side encoders), the
// derivative term takes the actuated joints' rates from the motors instead of the links. Through
// a compliant gear the link's rate lags the rotor's near the rotor-on-spring mode (17-30 Hz on
// the harsh robot), so damping driven by it is non-collocated and leaves that mode undamped (it
// felled every harsh walk); a torque on the rotor against the rotor's own rate always takes energy
// out of it. The phase term (dhd/dtheta times the stance leg's rate), the model terms and the
// friction compensation stay on the links. With a rigid gear the two rates are the same.
//
// Bounded collocated damping: an impact makes the links' rates jump while the rotors, behind
// their gear springs, keep theirs, and the gear mode then rings with the rotors 1-3 rad/s off the
// gait's rates. The derivative term at the law's gain (81-194 N m s/rad on the legs' rotors) asks
// 150 N m and more for that, every touchdown. With derivative_bound_fraction > 0 the derivative
// term's torque on each joint, (LgLf h)^-1 (-kd ydot), is bounded at that fraction of the joint's
// torque limit, the rest of the law unchanged: a linear damper for the small errors of a step, a
// constant-torque one against the impact's ringing. Either way its torque opposes the rotor's
// error rate, so it still takes energy out of the gear mode, more slowly; the gear's own
// damping does the rest (docs/estimation.md, "Collocated damping").
#pragma once

#include "control/gait.h"
#include "model/actuators.h"
#include "model/dynamics.h"

namespace biped {

struct ControlOutput {
  Vec6<double> u;  // saturated motor torques, model order (stance hip, stance knee, ...)
  Vec6<double> u_unsaturated;
  Vec6<double> friction;  // the nominal friction compensated at these rates (u - friction drives the joints)
  Vec6<double> y, dy;     // outputs and their rates
  double s;               // normalized phase
  bool saturated;
  bool damping_bounded;  // the derivative term's torque was at its bound on some joint
  bool valid;            // false when the decoupling matrix is singular (u is then zero)
};

ControlOutput hzdControl(const GaitParameters& gait, const Vec7<double>& q, const Vec7<double>& qd);
// The same with the model terms at (q, qd) already computed (shared with the estimators).
// motor_rate: the actuated coordinates' motor-side rates (model order, joint side), or nullptr.
// derivative_bound_fraction: with motor_rate, the bound of the derivative term's torque per joint
// as a fraction of its torque limit (above); 0: unbounded.
ControlOutput hzdControl(const GaitParameters& gait, const Vec7<double>& q, const Vec7<double>& qd,
                         const DynamicsTerms<double>& terms, const Vec6<double>* motor_rate = nullptr,
                         double derivative_bound_fraction = 0.0);

}  // namespace biped
