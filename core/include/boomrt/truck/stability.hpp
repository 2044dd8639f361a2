#pragma once
// Tip-over stability measures of the truck carrying the boom.
//  (a) min_load_ratio: the smallest wheel load over that wheel's static load with
//      the boom removed (level ground), 1 = as parked, 0 = lifted.
//  (b) the centre of pressure of the ground loads and its distance inside the
//      wheel polygon: min over edges of the signed distance to the edge's line,
//      positive inside, negative outside.
//  (c) the force-angle stability measure (Papadopoulos and Rey, ICRA 1996): for
//      each tipping axis (polygon edge, at the ground), the angle between the net
//      force f* (the net non-support force on the vehicle, its moment about the
//      axis folded in as an equivalent couple) and the axis normal l from the
//      reference point to the axis; beta = min over edges of theta_i * |f_r|.
//      Positive is stable, zero is the onset of tip-over about that edge.
// The reference point is the sprung CG, where the boom's CG wrench is given; the
// net force is the truck's weight plus the boom's force and the net moment is the
// boom's moment plus the unsprung weights' moment. That is the combined truck+boom
// system, whose moment about every tipping axis this reproduces exactly, so beta
// changes sign exactly when the centre of pressure crosses that edge.
#include <cmath>
#include <limits>

#include "boomrt/core/types.hpp"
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
  S force_angle_Nrad = S(0);          // beta = min theta_i |f_r|
  S force_angle_rad = S(0);           // min theta_i
  Edge critical_edge = Edge::kNone;   // edge of the minimum force angle
  // theta_i per edge (front, left, rear, right). assess_truck() fills all four;
  // the per-tick evaluate_stability() only the critical edge's (the rest NaN), as
  // it finds the minimum by a pseudo-angle and calls atan2 once.
  std::array<S, kEdges> edge_angle_rad{};
  bool tip_over = false;              // no equilibrium: CoP outside or beta < 0
  bool tip_over_imminent = false;     // tip_over, or a measure below its threshold
  bool rejected_input = false;        // non-finite loads, wrench or gravity: fail safe,
                                      // both flags set, measures not computed
};

namespace detail {

// A value that orders angles atan2(y, x) in (-pi, pi] like the angles themselves,
// with one division instead of an atan2 (the "diamond angle", made signed).
template <typename S>
S pseudo_angle(S y, S x) {
  const S sum = std::fabs(x) + std::fabs(y);
  if (!(sum > S(0))) return S(0);
  const S r = y / sum;  // in [-1, 1]
  if (x >= S(0)) return r;
  return y >= S(0) ? S(2) - r : S(-2) - r;
}

// Signed distance of a point (truck axes, ground plane) inside the wheel polygon:
// the minimum over the edges, positive inside; `edge` gets the nearest one.
template <typename S>
S polygon_margin(const TruckModel<S>& m, S x_m, S y_m, Edge& edge) {
  S margin = std::numeric_limits<S>::max();
  for (std::size_t e = 0; e < kEdges; ++e) {
    const S d = m.edge_normal_x[e] * x_m + m.edge_normal_y[e] * y_m - m.edge_offset_m[e];
    if (d < margin) {
      margin = d;
      edge = static_cast<Edge>(e);
    }
  }
  return margin;
}

template <typename S>
void fill_stability(const TruckModel<S>& m, const WheelLoads<S>& loads, S cop_x_m, S cop_y_m,
                    bool cop_valid, const Wrench<S>& cg_wrench, const Vec3<S>& gravity_mps2,
                    const StabilityThresholds<S>& thr, bool all_edge_angles, Stability<S>& st) {
  // (a) load ratio.
  st.min_load_ratio = std::numeric_limits<S>::max();
  for (std::size_t i = 0; i < kCorners; ++i) {
    const S r = loads.load_N[i] * m.inverse_static_load_perN[i];
    if (r < st.min_load_ratio) {
      st.min_load_ratio = r;
      st.min_load_corner = static_cast<Corner>(i);
    }
  }
  // (b) centre of pressure margin.
  st.cop_x_m = cop_x_m;
  st.cop_y_m = cop_y_m;
  st.cop_margin_m = polygon_margin(m, cop_x_m, cop_y_m, st.cop_edge);
  if (!cop_valid) {
    // Nothing pushes the truck onto the ground: no centre of pressure exists.
    st.cop_margin_m = -std::numeric_limits<S>::max();
    st.cop_edge = Edge::kNone;
  }
  // (c) force angle, with the per-edge geometry precomputed in the model.
  const Vec3<S> f_r = cg_wrench.force_N + m.vehicle_mass_kg * gravity_mps2;
  const Vec3<S> n_r = cg_wrench.moment_Nm + m.unsprung_first_moment_kgm.cross(gravity_mps2);
  const S f_norm = f_r.norm();
  S best = std::numeric_limits<S>::max();
  S best_y = S(0), best_x = S(1);
  for (std::size_t e = 0; e < kEdges; ++e) {
    const Vec3<S>& axis = m.tip_axis[e];
    // f* = f_r without its component along the axis, plus the moment about the
    // axis as an equivalent force at l.
    const Vec3<S> f_star = f_r - axis.dot(f_r) * axis + axis.dot(n_r) * m.tip_couple_per_Nm[e];
    // In the plane normal to the axis: u outward (horizontal), w up. Stable when
    // f* points inside l, i.e. the 2-D cross product l x f* is negative.
    const S f_u = -(f_star.x() * m.edge_normal_x[e] + f_star.y() * m.edge_normal_y[e]);
    const S f_w = f_star.z();
    const S l_u = m.tip_normal_out_m[e], l_w = m.tip_normal_up_m[e];
    const S y = l_w * f_u - l_u * f_w;  // theta = atan2(y, x)
    const S x = l_u * f_u + l_w * f_w;
    const S p = pseudo_angle(y, x);
    if (p < best) {
      best = p;
      best_y = y;
      best_x = x;
      st.critical_edge = static_cast<Edge>(e);
    }
    st.edge_angle_rad[e] = all_edge_angles ? std::atan2(y, x) : std::numeric_limits<S>::quiet_NaN();
  }
  st.force_angle_rad = std::atan2(best_y, best_x);
  if (st.critical_edge != Edge::kNone) st.edge_angle_rad[index(st.critical_edge)] = st.force_angle_rad;
  st.force_angle_Nrad = st.force_angle_rad * f_norm;
  st.tip_over = st.tip_over || st.cop_margin_m < S(0) || st.force_angle_Nrad < S(0);
  st.tip_over_imminent = st.tip_over || st.min_load_ratio < thr.min_load_ratio ||
                         st.cop_margin_m < thr.min_cop_margin_m ||
                         st.force_angle_Nrad < thr.min_force_angle_Nrad;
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
  if (!(total_load_N > S(0))) {
    cop_x_m = S(0);
    cop_y_m = S(0);
    return false;
  }
  cop_x_m = my / total_load_N;
  cop_y_m = mx / total_load_N;
  return true;
}

// Stability of the present tick from measured or simulated wheel loads (the CoP
// is the loads' own), with the CG wrench and gravity of the same tick.
// How far inside the wheel polygon the centre of pressure of a wrench's ground
// reaction lies [m], from the wrench alone (no load solve): the cheap margin the
// envelope protection evaluates twice per tick. The lowest finite value when
// nothing presses the truck onto the ground.
template <typename S>
S applied_cop_margin(const TruckModel<S>& m, const Wrench<S>& w, const Vec3<S>& gravity_mps2) {
  S x = S(0), y = S(0), total = S(0);
  if (!applied_centre_of_pressure(m, w, gravity_mps2, x, y, total)) return -std::numeric_limits<S>::max();
  Edge edge = Edge::kNone;
  return detail::polygon_margin(m, x, y, edge);
}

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
  detail::fill_stability(m, loads, valid ? sx / sn : S(0), valid ? sy / sn : S(0), valid,
                         cg_wrench, gravity_mps2, thr, false, st);
  return st;
}

}  // namespace truck
}  // namespace boomrt
