#pragma once
// Tip-over stability measures of the truck carrying the boom.
//  (a) min_load_ratio: the smallest wheel load over that wheel's static load with
//      the boom removed (level ground), 1 = as parked, 0 = lifted.
//  (b) the centre of pressure of the ground loads and its distance inside the
//      wheel polygon: min over edges of the signed distance to the edge's line,
//      positive inside, negative outside.
//  (c) the force-angle stability measure (Papadopoulos and Rey, ICRA 1996): for
//      each tipping axis (polygon edge, at the ground), the angle between the net
//      force f* (the net non-support force on the vehicle, inertial forces
//      included, its moment about the axis folded in as an equivalent couple) and
//      the axis normal l from the reference point to the axis; beta = min over
//      edges of theta_i * |f_r|. Positive is stable, zero is the onset of tip-over
//      about that edge.
// The reference point is the sprung CG, where the boom's CG wrench is given.
//
// Two net wrenches, two force angles:
//  * applied_force_angle: the boom's wrench plus the vehicle's weight, the truck's
//    own accelerations left out. It is P&R for a rigid truck, or for this wrench
//    held until the truck is at rest: negative means the boom's wrench exceeds what
//    the truck can hold statically. It changes sign exactly where the applied
//    centre of pressure (applied_centre_of_pressure) crosses the edge.
//  * force_angle (per tick, evaluate_stability): P&R with every inertial force,
//    the sprung body's heave/roll/pitch and the wheels' included. Newton-Euler of
//    the whole vehicle makes that net wrench minus the ground's, so it follows from
//    the wheel loads (and the tires' horizontal reaction of the applied horizontal
//    force): the restoring moment about edge e is  sum_i N_i d_ie  (d_ie: corner
//    i's distance inside e). It agrees in sign with the loads' centre of pressure
//    and is zero exactly when both wheels off an edge carry nothing (the truck
//    pivots on that edge). On the compliant truck the two differ during fast
//    transients: a 12 ms wrench pulse beyond tip-over is taken by the body's roll
//    inertia (roll period ~0.4 s) and no wheel lifts.
// assess_truck() is quasi-static (the truck at rest), where the two coincide.
#include <cmath>
#include <limits>

#include "boomrt/dynamics/atan2_fixed_cost.hpp"
#include "boomrt/dynamics/types.hpp"
#include "boomrt/truck/corner.hpp"
#include "boomrt/truck/model.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/state.hpp"

namespace boomrt {
namespace truck {

// A measure below its threshold raises tip_over_imminent.
template <typename S>
struct StabilityThresholds {
  S min_load_ratio = S(0.10);
  S min_cop_margin_m = S(0.10);
  S min_force_angle_Nrad = S(2000);  // about 0.035 rad at the default truck's weight
};

// Which threshold check_thresholds() refused, with its suggested TOML key.
enum class ThresholdField : unsigned char { kNone, kMinLoadRatio, kMinCopMargin, kMinForceAngle };

constexpr const char* threshold_field_key(ThresholdField f) {
  switch (f) {
    case ThresholdField::kNone: return "";
    case ThresholdField::kMinLoadRatio: return "truck.stability.min_load_ratio";
    case ThresholdField::kMinCopMargin: return "truck.stability.min_cop_margin";
    case ThresholdField::kMinForceAngle: return "truck.stability.min_force_angle";
  }
  return "";
}

// Thresholds must be finite and not negative (a negative one would never warn
// before the truck actually tips).
template <typename S>
TruckError check_thresholds(const StabilityThresholds<S>& t, ThresholdField* where) {
  const S values[] = {t.min_load_ratio, t.min_cop_margin_m, t.min_force_angle_Nrad};
  const ThresholdField fields[] = {ThresholdField::kMinLoadRatio, ThresholdField::kMinCopMargin,
                                   ThresholdField::kMinForceAngle};
  for (std::size_t k = 0; k < 3; ++k) {
    const TruckError e = detail::check_non_negative(values[k]);
    if (e != TruckError::kOk) {
      if (where != nullptr) *where = fields[k];
      return e;
    }
  }
  if (where != nullptr) *where = ThresholdField::kNone;
  return TruckError::kOk;
}

template <typename S>
struct Stability {
  S min_load_ratio = S(0);
  Corner min_load_corner = Corner::kFrontLeft;
  S cop_x_m = S(0);                   // centre of pressure, truck axes, ground plane
  S cop_y_m = S(0);
  S cop_margin_m = S(0);              // signed distance inside the wheel polygon
  Edge cop_edge = Edge::kNone;        // edge nearest the centre of pressure
  S force_angle_Nrad = S(0);          // beta = min theta_i |f_r|, inertia included
  S force_angle_rad = S(0);           // min theta_i
  Edge critical_edge = Edge::kNone;   // edge of the minimum force angle
  // theta_i per edge (front, left, rear, right). assess_truck() fills all four;
  // the per-tick evaluate_stability() only the critical edge's (the rest NaN), as
  // it finds the minimum by a pseudo-angle and calls atan2 once per force angle.
  std::array<S, kEdges> edge_angle_rad{};
  // The force angle of the boom's wrench and the weight alone (rigid truck / the
  // wrench held): per tick a prediction, not the truck's present state.
  S applied_force_angle_Nrad = S(0);
  S applied_force_angle_rad = S(0);
  Edge applied_critical_edge = Edge::kNone;
  bool applied_tip_over = false;      // the wrench, held, has no equilibrium
  bool tip_over = false;              // no support margin: per tick, pivoting on an
                                      // edge or off the ground; quasi-static, no
                                      // equilibrium (CoP outside or beta < 0)
  bool tip_over_imminent = false;     // tip_over, applied_tip_over, or a measure
                                      // (either force angle) below its threshold
  bool rejected_input = false;        // non-finite loads, wrench or gravity: fail safe,
                                      // both flags set, measures not computed
};

namespace detail {

// A value that orders angles atan2(y, x) in (-pi, pi] like the angles themselves,
// with one division instead of an atan2 (the "diamond angle", made signed). A
// negative zero y with x < 0 is -pi for atan2, so it orders first here too.
// Selects, not branches: the same work for every input.
template <typename S>
S pseudo_angle(S y, S x) {
  const S sum = std::fabs(x) + std::fabs(y);
  const S r = y / (sum > S(0) ? sum : S(1));  // in [-1, 1]; 0 for a zero vector
  const S behind = std::signbit(y) ? S(-2) - r : S(2) - r;
  return x >= S(0) || !(sum > S(0)) ? r : behind;
}

// Signed distance of a point (truck axes, ground plane) inside the wheel polygon:
// the minimum over the edges, positive inside; `edge` gets the nearest one.
template <typename S>
S polygon_margin(const TruckModel<S>& m, S x_m, S y_m, Edge& edge) {
  S margin = std::numeric_limits<S>::max();
  for (std::size_t e = 0; e < kEdges; ++e) {
    const S d = m.edge_normal_x[e] * x_m + m.edge_normal_y[e] * y_m - m.edge_offset_m[e];
    const bool lower = d < margin;
    margin = lower ? d : margin;
    edge = lower ? static_cast<Edge>(e) : edge;
  }
  return margin;
}

// Per tipping axis, in the plane normal to it: y = l x f* (the restoring moment of
// the net wrench about the axis [N m], positive when f* points inside l) and
// x = l . f*, so theta = atan2(y, x); f_norm = |f_r|.
template <typename S>
struct EdgeForceAngles {
  std::array<S, kEdges> y{};
  std::array<S, kEdges> x{};
  S f_norm = S(0);
};

// l . f* = l . f_r (the couple's equivalent force is normal to l); in-plane
// components: u outward (horizontal), w up.
template <typename S>
S normal_dot_force(const TruckModel<S>& m, std::size_t e, const Vec3<S>& f_r) {
  const S f_u = -(f_r.x() * m.edge_normal_x[e] + f_r.y() * m.edge_normal_y[e]);
  return m.tip_normal_out_m[e] * f_u + m.tip_normal_up_m[e] * f_r.z();
}

// The applied net wrench: the boom's wrench plus the weights, no truck inertia.
template <typename S>
EdgeForceAngles<S> applied_edge_force_angles(const TruckModel<S>& m, const Wrench<S>& cg_wrench,
                                             const Vec3<S>& gravity_mps2) {
  EdgeForceAngles<S> out;
  const Vec3<S> f_r = cg_wrench.force_N + m.vehicle_mass_kg * gravity_mps2;
  const Vec3<S> n_r = cg_wrench.moment_Nm + m.unsprung_first_moment_kgm.cross(gravity_mps2);
  out.f_norm = f_r.norm();
  for (std::size_t e = 0; e < kEdges; ++e) {
    const Vec3<S>& axis = m.tip_axis[e];
    // f* = f_r without its component along the axis, plus the moment about the
    // axis as an equivalent force at l.
    const Vec3<S> f_star = f_r - axis.dot(f_r) * axis + axis.dot(n_r) * m.tip_couple_per_Nm[e];
    const S f_u = -(f_star.x() * m.edge_normal_x[e] + f_star.y() * m.edge_normal_y[e]);
    const S f_w = f_star.z();
    const S l_u = m.tip_normal_out_m[e], l_w = m.tip_normal_up_m[e];
    out.y[e] = l_w * f_u - l_u * f_w;
    out.x[e] = l_u * f_u + l_w * f_w;
  }
  return out;
}

// The net wrench with every inertial force, from the ground's reaction: the loads
// vertically, and horizontally the tires' reaction of the applied horizontal force
// (the ride model has no horizontal motion). Restoring moment: sum_i N_i d_ie.
template <typename S>
EdgeForceAngles<S> loaded_edge_force_angles(const TruckModel<S>& m, const WheelLoads<S>& loads,
                                            const Wrench<S>& cg_wrench, const Vec3<S>& gravity_mps2) {
  EdgeForceAngles<S> out;
  S total_N = S(0);
  for (std::size_t i = 0; i < kCorners; ++i) total_N += loads.load_N[i];
  const Vec3<S> f_applied = cg_wrench.force_N + m.vehicle_mass_kg * gravity_mps2;
  const Vec3<S> f_r(f_applied.x(), f_applied.y(), -total_N);
  out.f_norm = f_r.norm();
  for (std::size_t e = 0; e < kEdges; ++e) {
    S moment = S(0);
    for (std::size_t i = 0; i < kCorners; ++i) moment += loads.load_N[i] * m.corner_lever_m[e][i];
    // Loads are >= 0, so this moment is; at lift-off rounding (e.g. fused multiply-adds)
    // can leave it a hair below 0, which the angle would read as half a turn.
    out.y[e] = moment > S(0) ? moment : S(0);
    out.x[e] = normal_dot_force(m, e, f_r);
  }
  return out;
}

// The minimum over the edges (by pseudo-angle, one constant-cost atan2), and
// every edge's angle when `per_edge` is given. Returns the smallest restoring
// moment [N m].
template <typename S>
S min_force_angle(const EdgeForceAngles<S>& a, S& angle_rad, S& beta_Nrad, Edge& edge,
                  std::array<S, kEdges>* per_edge) {
  S best = std::numeric_limits<S>::max();
  S best_y = S(0), best_x = S(1);
  S min_moment = std::numeric_limits<S>::max();
  for (std::size_t e = 0; e < kEdges; ++e) {
    const S p = pseudo_angle(a.y[e], a.x[e]);
    const bool lower = p < best;
    best = lower ? p : best;
    best_y = lower ? a.y[e] : best_y;
    best_x = lower ? a.x[e] : best_x;
    edge = lower ? static_cast<Edge>(e) : edge;
    min_moment = a.y[e] < min_moment ? a.y[e] : min_moment;
    if (per_edge != nullptr) (*per_edge)[e] = atan2_fixed_cost(a.y[e], a.x[e]);
  }
  angle_rad = atan2_fixed_cost(best_y, best_x);
  beta_Nrad = angle_rad * a.f_norm;
  return min_moment;
}

// (a) and (b): load ratio and the centre of pressure's margin.
template <typename S>
void fill_load_measures(const TruckModel<S>& m, const WheelLoads<S>& loads, S cop_x_m, S cop_y_m,
                        bool cop_valid, Stability<S>& st) {
  st.min_load_ratio = std::numeric_limits<S>::max();
  for (std::size_t i = 0; i < kCorners; ++i) {
    const S r = loads.load_N[i] * m.inverse_static_load_perN[i];
    const bool lower = r < st.min_load_ratio;
    st.min_load_ratio = lower ? r : st.min_load_ratio;
    st.min_load_corner = lower ? static_cast<Corner>(i) : st.min_load_corner;
  }
  st.cop_x_m = cop_x_m;
  st.cop_y_m = cop_y_m;
  st.cop_margin_m = polygon_margin(m, cop_x_m, cop_y_m, st.cop_edge);
  if (!cop_valid) {
    // Nothing pushes the truck onto the ground: no centre of pressure exists.
    st.cop_margin_m = -std::numeric_limits<S>::max();
    st.cop_edge = Edge::kNone;
  }
}

template <typename S>
void fill_applied_force_angle(const TruckModel<S>& m, const Wrench<S>& cg_wrench,
                              const Vec3<S>& gravity_mps2, Stability<S>& st) {
  (void)min_force_angle(applied_edge_force_angles(m, cg_wrench, gravity_mps2), st.applied_force_angle_rad,
                        st.applied_force_angle_Nrad, st.applied_critical_edge,
                        static_cast<std::array<S, kEdges>*>(nullptr));
  // Nothing presses the truck onto the ground (sum N = -F_z - m_v g_z <= 0).
  const S pressing_N = -cg_wrench.force_N.z() - m.vehicle_mass_kg * gravity_mps2.z();
  st.applied_tip_over = st.applied_force_angle_Nrad < S(0) || !(pressing_N > S(0));
}

template <typename S>
void fill_imminent(const StabilityThresholds<S>& thr, Stability<S>& st) {
  // | on bools, not ||: no branches, the same instructions for every input.
  st.tip_over_imminent = st.tip_over | st.applied_tip_over | (st.min_load_ratio < thr.min_load_ratio) |
                         (st.cop_margin_m < thr.min_cop_margin_m) |
                         (st.force_angle_Nrad < thr.min_force_angle_Nrad) |
                         (st.applied_force_angle_Nrad < thr.min_force_angle_Nrad);
}

}  // namespace detail

// The centre of pressure that the applied loads require, from the whole vehicle's
// vertical force and moment balance about the CG (valid whether or not the truck
// can stand: outside the polygon it says where it would have to be):
//   sum N         = -F_z - m_v g_z
//   sum y_i N_i   = -M_x + h (F_y + m_s g_y) - g_z sum y_i m_u,i
//   sum x_i N_i   =  M_y + h (F_x + m_s g_x) - g_z sum x_i m_u,i
// Returns false when the loads would lift the whole truck (sum N <= 0).
template <typename S>
bool applied_centre_of_pressure(const TruckModel<S>& m, const Wrench<S>& w,
                                const Vec3<S>& gravity_mps2, S& cop_x_m, S& cop_y_m,
                                S& total_load_N) {
  const S gz = gravity_mps2.z();
  const S h = m.cg_height_m;
  S sum_xm = S(0), sum_ym = S(0);
  for (std::size_t i = 0; i < kCorners; ++i) {
    sum_xm += m.x_m[i] * m.unsprung_mass_kg[i];
    sum_ym += m.y_m[i] * m.unsprung_mass_kg[i];
  }
  total_load_N = -w.force_N.z() - m.vehicle_mass_kg * gz;
  const S my = w.moment_Nm.y() + h * (w.force_N.x() + m.sprung_mass_kg * gravity_mps2.x()) - gz * sum_xm;
  const S mx = -w.moment_Nm.x() + h * (w.force_N.y() + m.sprung_mass_kg * gravity_mps2.y()) - gz * sum_ym;
  // Selects, not a branch around the divisions: the same work for every input.
  const bool pressed = total_load_N > S(0);
  const S divisor = boomrt::detail::select_by_mask(pressed, total_load_N, S(1));
  cop_x_m = boomrt::detail::select_by_mask(pressed, my / divisor, S(0));
  cop_y_m = boomrt::detail::select_by_mask(pressed, mx / divisor, S(0));
  return pressed;
}

// How far inside the wheel polygon the centre of pressure of a wrench's ground
// reaction lies [m], from the wrench alone (no load solve): the cheap margin the
// envelope protection evaluates twice per tick. The lowest finite value when
// nothing presses the truck onto the ground.
template <typename S>
S applied_cop_margin(const TruckModel<S>& m, const Wrench<S>& w, const Vec3<S>& gravity_mps2) {
  S x = S(0), y = S(0), total = S(0);
  const bool pressed = applied_centre_of_pressure(m, w, gravity_mps2, x, y, total);
  Edge edge = Edge::kNone;
  const S margin = detail::polygon_margin(m, x, y, edge);  // of (0, 0) when not pressed: unused
  return boomrt::detail::select_by_mask(pressed, margin, -std::numeric_limits<S>::max());
}

// Stability of the present tick from measured or simulated wheel loads, with the
// CG wrench and gravity of the same tick: the CoP is the loads' own and the force
// angle includes the truck's inertia (it follows from the loads), so both describe
// the truck as it moves; tip_over = pivoting on an edge (both wheels off it carry
// nothing) or off the ground. The applied_* force angle is the wrench's alone.
template <typename S>
Stability<S> evaluate_stability(const TruckModel<S>& m, const WheelLoads<S>& loads,
                                const Wrench<S>& cg_wrench, const Vec3<S>& gravity_mps2,
                                const StabilityThresholds<S>& thr) {
  Stability<S> st;
  bool finite = cg_wrench.force_N.allFinite() && cg_wrench.moment_Nm.allFinite() &&
                gravity_mps2.allFinite();
  for (std::size_t i = 0; i < kCorners; ++i) finite = finite && std::isfinite(loads.load_N[i]);
  if (!finite) {
    st.rejected_input = true;
    st.tip_over = true;
    st.applied_tip_over = true;
    st.tip_over_imminent = true;
    return st;
  }
  S sx = S(0), sy = S(0), sn = S(0);
  for (std::size_t i = 0; i < kCorners; ++i) {
    sx += m.x_m[i] * loads.load_N[i];
    sy += m.y_m[i] * loads.load_N[i];
    sn += loads.load_N[i];
  }
  const bool valid = sn > S(0);
  const S sn_divisor = boomrt::detail::select_by_mask(valid, sn, S(1));
  detail::fill_load_measures(m, loads, boomrt::detail::select_by_mask(valid, sx / sn_divisor, S(0)),
                             boomrt::detail::select_by_mask(valid, sy / sn_divisor, S(0)), valid, st);
  const S min_moment_Nm =
      detail::min_force_angle(detail::loaded_edge_force_angles(m, loads, cg_wrench, gravity_mps2),
                              st.force_angle_rad, st.force_angle_Nrad, st.critical_edge,
                              static_cast<std::array<S, kEdges>*>(nullptr));
  for (std::size_t e = 0; e < kEdges; ++e) st.edge_angle_rad[e] = std::numeric_limits<S>::quiet_NaN();
  if (st.critical_edge != Edge::kNone) st.edge_angle_rad[index(st.critical_edge)] = st.force_angle_rad;
  detail::fill_applied_force_angle(m, cg_wrench, gravity_mps2, st);
  // Loads are >= 0, so the support's moment about an edge is >= 0: it reaches 0
  // (exactly, the edge's own corners have zero lever) when the other pair lifts.
  st.tip_over = !valid || !(min_moment_Nm > S(0));
  detail::fill_imminent(thr, st);
  return st;
}

}  // namespace truck
}  // namespace boomrt
