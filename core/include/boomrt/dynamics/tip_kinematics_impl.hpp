#pragma once
// TipChain's definitions (tip_kinematics.hpp).

namespace boomrt {

namespace detail {
// pi as a constant of the core: M_PI is POSIX, not C++, and absent on bare-metal newlib.
inline constexpr double kTipPi = 3.14159265358979323846;
}  // namespace detail

inline const char* to_string(TipChainError e) {
  switch (e) {
    case TipChainError::kOk: return "ok";
    case TipChainError::kTooFewJoints: return "fewer than four joints";
    case TipChainError::kNoTurntable: return "joint 1 is not a revolute about the vertical through frame 0's origin";
    case TipChainError::kNoLowerBoom: return "joint 2 is not a revolute with a horizontal axis (alpha = pi/2, d = 0)";
    case TipChainError::kNotPlanar: return "a joint after the lower boom, or the tool, leaves the boom's plane";
    case TipChainError::kNotThreeRevolutes: return "the boom's plane needs exactly three revolute joints";
    case TipChainError::kTwoPrismatic: return "more than one prismatic joint";
  }
  return "?";
}

template <typename S, int N>
TipChainError TipChain<S, N>::configure(const Model<S, N>& m) {
  model_ = nullptr;
  error_ = TipChainError::kTooFewJoints;
  if (N < 4) return error_;
  const S eps = S(1e-12);
  const auto zero = [&](S v) { return std::fabs(v) <= eps; };
  if (m.type[0] != JointType::kRevolute || !zero(m.sin_alpha[0]) || !(m.cos_alpha[0] > S(0)) ||
      !zero(m.p_fixed[0].x()) || !zero(m.p_fixed[0].y())) {
    return error_ = TipChainError::kNoTurntable;
  }
  if (m.type[1] != JointType::kRevolute || !(std::fabs(m.sin_alpha[1] - S(1)) <= eps) || !zero(m.p_fixed[1].y()) ||
      !zero(m.p_fixed[1].z())) {
    return error_ = TipChainError::kNoLowerBoom;
  }
  int revolutes = 1;
  int prismatics = 0;
  revolute_[0] = 1;
  prismatic_ = -1;
  for (int i = 2; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!zero(m.sin_alpha[k]) || !(m.cos_alpha[k] > S(0)) || !zero(m.p_fixed[k].z())) {
      return error_ = TipChainError::kNotPlanar;
    }
    if (m.type[k] == JointType::kRevolute) {
      if (revolutes == 3) return error_ = TipChainError::kNotThreeRevolutes;
      revolute_[revolutes++] = i;
    } else {
      if (!zero(m.axis_parent[k].z())) return error_ = TipChainError::kNotPlanar;
      if (++prismatics > 1) return error_ = TipChainError::kTwoPrismatic;
      prismatic_ = i;
    }
  }
  if (revolutes != 3) return error_ = TipChainError::kNotThreeRevolutes;
  if (!zero(m.p_tool.z()) || !zero(m.R_tool(2, 0))) return error_ = TipChainError::kNotPlanar;
  pedestal_height_m_ = m.p_fixed[0].z();
  tool_angle_rad_ = std::atan2(m.R_tool(1, 0), m.R_tool(0, 0));
  if (prismatic_ >= 0) {
    free_min_ = m.q_min[static_cast<std::size_t>(prismatic_)];
    free_max_ = m.q_max[static_cast<std::size_t>(prismatic_)];
  } else {
    free_min_ = free_max_ = S(0);
  }
  model_ = &m;
  return error_ = TipChainError::kOk;
}

template <typename S, int N>
typename TipChain<S, N>::Planar TipChain<S, N>::offset_between(int from, int to, S free, S& fixed_angle) const {
  const Model<S, N>& m = *model_;
  Planar p;
  S angle = S(0);
  const int last = to < N ? to : N - 1;
  for (int k = from + 1; k <= last; ++k) {
    const auto i = static_cast<std::size_t>(k);
    S ox = m.p_fixed[i].x();
    S oy = m.p_fixed[i].y();
    if (m.type[i] == JointType::kPrismatic) {
      ox += free * m.axis_parent[i].x();
      oy += free * m.axis_parent[i].y();
    }
    const S c = std::cos(angle);
    const S s = std::sin(angle);
    p.x += c * ox - s * oy;
    p.y += s * ox + c * oy;
    if (k < to) angle += m.theta_rad[i];  // frames strictly between carry only their fixed turn
  }
  if (to == N) {
    const S c = std::cos(angle);
    const S s = std::sin(angle);
    p.x += c * m.p_tool.x() - s * m.p_tool.y();
    p.y += s * m.p_tool.x() + c * m.p_tool.y();
    angle += tool_angle_rad_;
  }
  fixed_angle = angle;
  return p;
}

template <typename S, int N>
bool TipChain<S, N>::within_limits_by_turns(int i, S& qi) const {
  const auto k = static_cast<std::size_t>(i);
  const S lo = model_->q_min[k];
  const S hi = model_->q_max[k];
  const S two_pi = S(2) * S(detail::kTipPi);
  const S base = std::remainder(qi, two_pi);  // in [-pi, pi]
  for (const int turns : {0, 1, -1, 2, -2}) {
    const S c = base + S(turns) * two_pi;
    if (c >= lo && c <= hi) {
      qi = c;
      return true;
    }
  }
  qi = base;
  return false;
}

template <typename S, int N>
TipSolveStatus TipChain<S, N>::solve(const Vec3<S>& t, S platform_rad, S free, TurntableBranch turntable,
                                     ElbowBranch elbow, VecN<S, N>& q) const {
  if (model_ == nullptr) return TipSolveStatus::kNotConfigured;
  const Model<S, N>& m = *model_;
  q.setZero();
  // The turntable's heading, and the target in the boom's plane (r along the heading, h up).
  const S rho = std::hypot(t.x(), t.y());
  const bool back = turntable == TurntableBranch::kBack;
  const S heading = std::atan2(t.y(), t.x()) + (back ? S(detail::kTipPi) : S(0));
  q[0] = heading - m.theta_rad[0];
  const S px = (back ? -rho : rho) - m.p_fixed[1].x();
  const S py = t.z() - pedestal_height_m_;

  const int ra = revolute_[0], rb = revolute_[1], rc = revolute_[2];
  S fixed_ab = S(0), fixed_bc = S(0), fixed_ct = S(0);
  const Planar u1 = offset_between(ra, rb, free, fixed_ab);
  const Planar u2 = offset_between(rb, rc, free, fixed_bc);
  const Planar u3 = offset_between(rc, N, free, fixed_ct);
  // The bucket pivot's frame angle follows from the platform's; the wrist point from it.
  const S phi_c = platform_rad - fixed_ct;
  const S cc = std::cos(phi_c), sc = std::sin(phi_c);
  const S wx = px - (cc * u3.x - sc * u3.y);
  const S wy = py - (sc * u3.x + cc * u3.y);
  const S l1 = std::hypot(u1.x, u1.y);
  const S l2 = std::hypot(u2.x, u2.y);
  const S w2 = wx * wx + wy * wy;
  TipSolveStatus status = TipSolveStatus::kOk;
  S cos_g = S(1);
  if (!(l1 * l2 > S(1e-12))) {
    status = TipSolveStatus::kUnreachable;
  } else {
    cos_g = (w2 - l1 * l1 - l2 * l2) / (S(2) * l1 * l2);
    if (!(cos_g >= S(-1) - S(1e-12) && cos_g <= S(1) + S(1e-12))) status = TipSolveStatus::kUnreachable;
  }
  cos_g = cos_g > S(1) ? S(1) : (cos_g < S(-1) ? S(-1) : cos_g);
  // gamma > 0 turns the upper boom up from the lower: the elbow then lies below the
  // line from the lower-boom pivot to the wrist.
  const S gamma = (elbow == ElbowBranch::kDown ? S(1) : S(-1)) * std::acos(cos_g);
  const S a = std::atan2(wy, wx) - std::atan2(l2 * std::sin(gamma), l1 + l2 * std::cos(gamma));
  const S phi_a = a - std::atan2(u1.y, u1.x);
  const S phi_b = a + gamma - std::atan2(u2.y, u2.x);
  q[ra] = phi_a - m.theta_rad[static_cast<std::size_t>(ra)];
  q[rb] = phi_b - (phi_a + fixed_ab) - m.theta_rad[static_cast<std::size_t>(rb)];
  q[rc] = phi_c - (phi_b + fixed_bc) - m.theta_rad[static_cast<std::size_t>(rc)];
  if (prismatic_ >= 0) q[prismatic_] = free;
  if (status != TipSolveStatus::kOk) return status;

  bool inside = true;
  for (const int i : {0, ra, rb, rc}) {
    S qi = q[i];
    inside = within_limits_by_turns(i, qi) && inside;
    q[i] = qi;
  }
  if (prismatic_ >= 0 && !(free >= free_min_ && free <= free_max_)) return TipSolveStatus::kFreeOutsideLimits;
  return inside ? TipSolveStatus::kOk : TipSolveStatus::kOutsideLimits;
}

}  // namespace boomrt
