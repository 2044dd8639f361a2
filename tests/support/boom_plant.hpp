#pragma once
// The boom as the plant of the tests' closed loops: the core's forward dynamics
// integrated by classic RK4 with the effort held over the step (fixed base, gravity
// along the slope it is given), encoders quantised. In the actuator modes other than
// effort the load-holding valves lock every joint.
#include <cmath>

#include "boomrt/can/joint_commands.hpp"
#include "boomrt/dynamics/boom.hpp"

namespace boomrt::test {

template <int N>
struct BoomPlant {
  const Model<double, N>* model = nullptr;
  Data<double, N> data;
  VecN<double, N> q = VecN<double, N>::Zero();
  VecN<double, N> qd = VecN<double, N>::Zero();
  BaseMotion<double> base = BaseMotion<double>::fixed(9.80665);
  double quantum = 1e-5;  // encoder resolution [rad] or [m]

  VecN<double, N> accel(const VecN<double, N>& x, const VecN<double, N>& v, const VecN<double, N>& tau) {
    forward_dynamics(*model, data, x, v, tau, base);
    return data.qdd;
  }

  // One step of dt with the joints driven by effort.
  void step(const VecN<double, N>& effort, double dt) {
    const VecN<double, N> a1 = accel(q, qd, effort);
    const VecN<double, N> a2 = accel(q + 0.5 * dt * qd, qd + 0.5 * dt * a1, effort);
    const VecN<double, N> a3 = accel(q + 0.5 * dt * (qd + 0.5 * dt * a1), qd + 0.5 * dt * a2, effort);
    const VecN<double, N> a4 = accel(q + dt * (qd + 0.5 * dt * a2), qd + dt * a3, effort);
    q += dt * qd + dt * dt / 6.0 * (a1 + a2 + a3);
    qd += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  }

  // One step of dt in the actuators' mode: driven in effort mode, locked otherwise.
  void step(const VecN<double, N>& effort, can::CommandMode mode, double dt) {
    if (mode != can::CommandMode::kEffort) {
      qd.setZero();
      return;
    }
    step(effort, dt);
  }

  // What the encoders report.
  VecN<double, N> measured() const {
    VecN<double, N> m;
    for (int i = 0; i < N; ++i) m[i] = std::round(q[i] / quantum) * quantum;
    return m;
  }
};

}  // namespace boomrt::test
