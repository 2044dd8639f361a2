#pragma once
// The default 5-joint boom of config/f450_boom.toml (docs/config.md), built in code
// so the truck tests do not depend on the TOML loader.
#include <cmath>

#include "boomrt/dynamics/boom.hpp"

namespace boomrt::test {

inline ModelParams<double, 5> default_boom_params(double payload_kg) {
  const double pi = 3.14159265358979323846;
  ModelParams<double, 5> p;
  auto body = [](double mass, double com_x, double ixx, double iyy, double izz) {
    RigidBody<double> b;
    b.mass_kg = mass;
    b.com_m = Vec3<double>(com_x, 0.0, 0.0);
    b.inertia_com_kgm2 = Vec3<double>(ixx, iyy, izz).asDiagonal();
    return b;
  };
  JointParams<double>& turntable = p.joints[0];
  turntable.dh.d_m = 1.10;
  turntable.q_min = -15.0 * pi / 180.0;
  turntable.q_max = 370.0 * pi / 180.0;
  turntable.body = body(350.0, 0.305, 15.75, 18.728, 18.728);
  JointParams<double>& lower = p.joints[1];
  lower.dh.alpha_rad = pi / 2.0;
  lower.dh.a_m = 0.61;
  lower.q_min = 0.0;
  lower.q_max = pi / 2.0;
  lower.body = body(250.0, 1.267, 2.8125, 135.18, 135.18);
  JointParams<double>& upper = p.joints[2];
  upper.dh.a_m = 2.534;
  upper.q_min = -13.5 * pi / 180.0;
  upper.q_max = 80.0 * pi / 180.0;
  upper.body = body(180.0, 1.9315, 1.296, 224.4895, 224.4895);
  JointParams<double>& extension = p.joints[3];
  extension.type = JointType::kPrismatic;
  extension.axis = Vec3<double>(1.0, 0.0, 0.0);
  extension.q_min = 0.0;
  extension.q_max = 1.2;
  extension.body = body(70.0, 3.063, 0.2835, 15.075, 15.075);
  JointParams<double>& bucket = p.joints[4];
  bucket.dh.a_m = 3.863;
  bucket.q_min = -76.0 * pi / 180.0;
  bucket.q_max = 0.0;
  bucket.body = body(70.0, 0.45, 4.2875, 6.86875, 6.86875);
  p.tool.a_m = 0.9;
  p.payload.mass_kg = payload_kg;
  p.mount.position_m = Vec3<double>(-1.2, 0.0, 0.0);
  p.mount.yaw_rad = 0.0;
  p.gravity_mps2 = 9.80665;
  return p;
}

}  // namespace boomrt::test
