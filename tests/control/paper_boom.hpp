#pragma once
// The paper's 4-joint boom (turntable, lower boom, upper boom, bucket) with the
// default machine's geometry and bodies (config/f450_boom.toml without the
// extension, i.e. config/paper_4joint.toml).
#include <cmath>

#include "boomrt/dynamics/boom.hpp"

namespace boomrt::test {

inline ModelParams<double, 4> paper_boom_params() {
  ModelParams<double, 4> p;
  auto set = [&p](int i, double alpha, double a, double d, double q_min, double q_max,
                  double mass, double com_x, const Vec3<double>& inertia) {
    JointParams<double>& j = p.joints[static_cast<std::size_t>(i)];
    j.type = JointType::kRevolute;
    j.dh.alpha_rad = alpha;
    j.dh.a_m = a;
    j.dh.d_m = d;
    j.q_min = q_min;
    j.q_max = q_max;
    j.body.mass_kg = mass;
    j.body.com_m = Vec3<double>(com_x, 0.0, 0.0);
    j.body.inertia_com_kgm2 = inertia.asDiagonal();
  };
  const double pi = 3.14159265358979323846;
  set(0, 0.0, 0.0, 1.10, -15.0 * pi / 180.0, 370.0 * pi / 180.0, 350.0, 0.305,
      Vec3<double>(15.75, 18.728, 18.728));
  set(1, pi / 2.0, 0.61, 0.0, 0.0, pi / 2.0, 250.0, 1.267, Vec3<double>(2.8125, 135.18, 135.18));
  set(2, 0.0, 2.534, 0.0, -13.5 * pi / 180.0, 80.0 * pi / 180.0, 180.0, 1.9315,
      Vec3<double>(1.296, 224.4895, 224.4895));
  set(3, 0.0, 3.863, 0.0, 0.0, 76.0 * pi / 180.0, 70.0, 0.45,
      Vec3<double>(4.2875, 6.86875, 6.86875));
  p.tool.a_m = 0.9;
  p.payload.mass_kg = 159.0;
  p.gravity_mps2 = 9.80665;
  return p;
}

// The default 5-joint boom (config/f450_boom.toml): the paper's four joints plus the
// prismatic extension along the upper boom.
inline ModelParams<double, 5> default_boom_params() {
  const ModelParams<double, 4> p4 = paper_boom_params();
  ModelParams<double, 5> p;
  p.joints[0] = p4.joints[0];
  p.joints[1] = p4.joints[1];
  p.joints[2] = p4.joints[2];
  JointParams<double>& ext = p.joints[3];
  ext.type = JointType::kPrismatic;
  ext.axis = Vec3<double>(1.0, 0.0, 0.0);
  ext.q_min = 0.0;
  ext.q_max = 1.2;
  ext.body.mass_kg = 70.0;
  ext.body.com_m = Vec3<double>(3.063, 0.0, 0.0);
  ext.body.inertia_com_kgm2 = Vec3<double>(0.2835, 15.075, 15.075).asDiagonal();
  p.joints[4] = p4.joints[3];
  p.tool = p4.tool;
  p.payload = p4.payload;
  p.mount.position_m = Vec3<double>(-1.2, 0.0, 0.0);
  p.gravity_mps2 = p4.gravity_mps2;
  return p;
}

}  // namespace boomrt::test
