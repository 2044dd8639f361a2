// Cortex-M7 test image: the default 5-joint boom (config/f450_boom.toml) in double and
// in float, run through every core algorithm a controller calls each cycle. Its size
// (arm-none-eabi-size) is the cost of the code a firmware actually reaches; run under
// qemu-system-arm (-M mps2-an500) it also checks the results on the target's FPU:
//   1. at rest, the wrench on the truck is the boom's weight: force (0, 0, -m g) and
//      the moment of the weights of the bodies placed by forward kinematics;
//   2. forward_dynamics(q, qd, rnea(q, qd, qdd)) returns qdd;
//   3. the float boom agrees with the double boom.
// Model and workspace live in .bss, constructed once in place (no heap).
#include <cmath>
#include <cstdint>
#include <new>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/tip_kinematics.hpp"
#include "semihosting.hpp"

namespace {

constexpr int kJoints = 5;

template <typename S>
boomrt::JointParams<S> revolute(S alpha, S a, S d, S q_min, S q_max, S mass, S com_x, S ixx,
                                S iyy) {
  boomrt::JointParams<S> j;
  j.type = boomrt::JointType::kRevolute;
  j.dh = {alpha, a, d, S(0)};
  j.q_min = q_min;
  j.q_max = q_max;
  j.body.mass_kg = mass;
  j.body.com_m = boomrt::Vec3<S>(com_x, S(0), S(0));
  j.body.inertia_com_kgm2 = boomrt::Vec3<S>(ixx, iyy, iyy).asDiagonal();
  return j;
}

// The default machine of config/f450_boom.toml (schema: docs/config.md).
template <typename S>
boomrt::ModelParams<S, kJoints> default_boom() {
  boomrt::ModelParams<S, kJoints> p;
  p.joints[0] = revolute<S>(S(0), S(0), S(1.10), S(-0.2617993877991494), S(6.457718232379019),
                            S(350), S(0.305), S(15.75), S(18.728));
  p.joints[1] = revolute<S>(S(1.5707963267948966), S(0.61), S(0), S(0), S(1.5707963267948966),
                            S(250), S(1.267), S(2.8125), S(135.18));
  p.joints[2] = revolute<S>(S(0), S(2.534), S(0), S(-0.23561944901923448), S(1.3962634015954636),
                            S(180), S(1.9315), S(1.296), S(224.4895));
  p.joints[3] = revolute<S>(S(0), S(0), S(0), S(0), S(1.2), S(70), S(3.063), S(0.2835), S(15.075));
  p.joints[3].type = boomrt::JointType::kPrismatic;
  p.joints[3].axis = boomrt::Vec3<S>(S(1), S(0), S(0));
  p.joints[4] = revolute<S>(S(0), S(3.863), S(0), S(-1.3264502315156903), S(0), S(70), S(0.45),
                            S(4.2875), S(6.86875));
  p.tool = {S(0), S(0.9), S(0), S(0)};
  p.payload.mass_kg = S(159);
  p.mount.position_m = boomrt::Vec3<S>(S(-1.2), S(0), S(0));
  p.gravity_mps2 = S(9.80665);
  return p;
}

// Inputs come through volatile memory so that nothing is folded at compile time.
volatile double g_q[kJoints] = {0.3, 0.26, 0.5, 0.6, -0.4};
volatile double g_qd[kJoints] = {0.1, -0.2, 0.15, 0.05, 0.3};
volatile double g_qdd[kJoints] = {0.5, -0.4, 0.3, 0.2, -0.6};
volatile double g_tau_out[kJoints];

template <typename S>
struct Boom {
  boomrt::Model<S, kJoints> model;
  boomrt::Data<S, kJoints> data;
};
alignas(Boom<double>) unsigned char g_boom_d_storage[sizeof(Boom<double>)];
alignas(Boom<float>) unsigned char g_boom_f_storage[sizeof(Boom<float>)];

template <typename S>
struct Results {
  boomrt::VecN<S, kJoints> tau;
  double rest_force_error_N;    // |F_cg - (0, 0, -m g)|
  double rest_moment_error_Nm;  // |M_mount - sum c_i x m_i g|
  double weight_N;
  double roundtrip_error;       // max |qdd - forward_dynamics(rnea(qdd))|
  double tip_error_m;           // max over the branches: |tip(inverse(tip(q))) - tip(q)|
  double tip_joint_error;       // min over the branches: max |inverse(tip(q)) - q|
  bool ok;
};

template <typename S>
Results<S> run(unsigned char* storage) {
  using boomrt::VecN;
  using boomrt::Vec3;
  Results<S> r{};
  Boom<S>* boom = new (storage) Boom<S>();  // placement: no allocation
  const boomrt::ModelParams<S, kJoints> params = default_boom<S>();
  if (!boomrt::build_model(params, boom->model).ok()) return r;
  const auto& model = boom->model;
  auto& data = boom->data;

  VecN<S, kJoints> q, qd, qdd;
  for (int i = 0; i < kJoints; ++i) {
    q[i] = static_cast<S>(g_q[i]);
    qd[i] = static_cast<S>(g_qd[i]);
    qdd[i] = static_cast<S>(g_qdd[i]);
  }
  const auto base = boomrt::BaseMotion<S>::fixed(model.gravity_mps2);

  // 1. At rest: the boom's weight, located by forward kinematics (not by RNE).
  const VecN<S, kJoints> zero = VecN<S, kJoints>::Zero();
  boomrt::rnea(model, data, q, zero, zero, base);
  const boomrt::Wrench<S> mount = boomrt::mount_wrench(data);
  const boomrt::Wrench<S> cg = boomrt::cg_wrench(model, mount);
  boomrt::forward_kinematics(model, data, q);
  const Vec3<S> g(S(0), S(0), -model.gravity_mps2);
  Vec3<S> moment = Vec3<S>::Zero();
  S mass = S(0);
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJoints); ++i) {
    moment += data.com0_m[i].cross(model.mass_kg[i] * g);
    mass += model.mass_kg[i];
  }
  r.weight_N = static_cast<double>(mass * model.gravity_mps2);
  r.rest_force_error_N = static_cast<double>((cg.force_N - mass * g).norm());
  r.rest_moment_error_Nm = static_cast<double>((mount.moment_Nm - moment).norm());

  // 2. Moving: inverse then forward dynamics.
  r.tau = boomrt::rnea(model, data, q, qd, qdd, base);
  boomrt::mass_matrix(model, data, q);
  if (boomrt::forward_dynamics(model, data, q, qd, r.tau, base) != boomrt::DynamicsStatus::kOk) {
    return r;
  }
  r.roundtrip_error = static_cast<double>((data.qdd - qdd).cwiseAbs().maxCoeff());

  // 3. Tip space: the closed-form inverse of q's tip and platform pitch, with the
  //    telescope at q's extension, on every branch, back through forward kinematics.
  boomrt::TipChain<S, kJoints> chain;
  if (chain.configure(model) != boomrt::TipChainError::kOk) return r;
  const boomrt::TipPose<S> target = boomrt::tip_pose(model, data, q);
  r.tip_joint_error = 1e300;
  int solved = 0;
  for (int b = 0; b < 4; ++b) {
    VecN<S, kJoints> qs;
    const auto st = chain.solve(target.p0_m, target.platform_rad, q[chain.free_joint()],
                                (b & 1) != 0 ? boomrt::TurntableBranch::kBack : boomrt::TurntableBranch::kFront,
                                (b & 2) != 0 ? boomrt::ElbowBranch::kDown : boomrt::ElbowBranch::kUp, qs);
    if (st != boomrt::TipSolveStatus::kOk && st != boomrt::TipSolveStatus::kOutsideLimits) continue;
    ++solved;
    const boomrt::TipPose<S> back = boomrt::tip_pose(model, data, qs);
    r.tip_error_m = std::fmax(r.tip_error_m, static_cast<double>((back.p0_m - target.p0_m).norm()));
    r.tip_joint_error = std::fmin(r.tip_joint_error, static_cast<double>((qs - q).cwiseAbs().maxCoeff()));
  }
  r.ok = solved > 0;
  return r;
}

void report(const char* name, double value, int decimals) {
  boomrt::m7::write(name);
  boomrt::m7::write_fixed(value, decimals);
  boomrt::m7::write("\n");
}

bool check(const char* what, double error, double limit) {
  const bool pass = error <= limit;
  boomrt::m7::write(pass ? "  pass  " : "  FAIL  ");
  boomrt::m7::write(what);
  boomrt::m7::write(": ");
  boomrt::m7::write_scientific(error);
  boomrt::m7::write(" <= ");
  boomrt::m7::write_scientific(limit);
  boomrt::m7::write("\n");
  return pass;
}

}  // namespace

extern "C" int image_main() {
  const Results<double> rd = run<double>(g_boom_d_storage);
  const Results<float> rf = run<float>(g_boom_f_storage);
  boomrt::m7::write("boomrt cortex-m7: default 5-joint boom, double and float\n");
  if (!rd.ok || !rf.ok) {
    boomrt::m7::write("  FAIL  model or forward dynamics refused\n");
    return 1;
  }
  boomrt::m7::write("  tau (double) [N m, N]:");
  double tau_norm = 0.0;
  double float_error = 0.0;
  for (int i = 0; i < kJoints; ++i) {
    g_tau_out[i] = rd.tau[i];
    boomrt::m7::write(" ");
    boomrt::m7::write_fixed(rd.tau[i], 9);
    tau_norm = std::fmax(tau_norm, std::fabs(rd.tau[i]));
    float_error = std::fmax(float_error, std::fabs(static_cast<double>(rf.tau[i]) - rd.tau[i]));
  }
  boomrt::m7::write("\n");
  report("  boom weight [N]: ", rd.weight_N, 3);
  bool pass = true;
  // Relative limits: double to ~1e-12 of the load, float to ~1e-5 (24-bit mantissa).
  pass &= check("double: rest force error / weight", rd.rest_force_error_N / rd.weight_N, 1e-12);
  pass &= check("double: rest moment error / (weight m)", rd.rest_moment_error_Nm / rd.weight_N, 1e-12);
  pass &= check("double: |fd(rnea(qdd)) - qdd| [1/s^2]", rd.roundtrip_error, 1e-9);  // qdd is O(1)
  pass &= check("float: rest force error / weight", rf.rest_force_error_N / rf.weight_N, 1e-5);
  pass &= check("float: rest moment error / (weight m)", rf.rest_moment_error_Nm / rf.weight_N, 1e-5);
  pass &= check("float: |fd(rnea(qdd)) - qdd| [1/s^2]", rf.roundtrip_error, 1e-4);
  pass &= check("float vs double: max |tau_f - tau_d| / max |tau_d|", float_error / tau_norm, 1e-5);
  pass &= check("double: tip-space inverse, |tip error| [m]", rd.tip_error_m, 1e-9);
  pass &= check("double: tip-space inverse, joints recovered [rad, m]", rd.tip_joint_error, 1e-9);
  pass &= check("float: tip-space inverse, |tip error| [m]", rf.tip_error_m, 1e-4);
  report("  stack used [bytes]: ", boomrt::m7::stack_used_bytes(), 0);
  boomrt::m7::write(pass ? "boomrt cortex-m7: all checks passed\n" : "boomrt cortex-m7: CHECKS FAILED\n");
  return pass ? 0 : 1;
}
