#pragma once
// One call for tools (boomrt loads / envelope): quasi-static wheel loads plus every
// stability measure for a CG wrench on a given slope; and a check over many cases
// (poses, loads, slopes) such as the ANSI A92.2 stability tests.
#include <cstddef>
#include <limits>

#include "boomrt/truck/quasi_static.hpp"
#include "boomrt/truck/stability.hpp"

namespace boomrt {
namespace truck {

template <typename S>
struct TruckAssessment {
  QuasiStaticStatus status = QuasiStaticStatus::kRejectedInput;
  WheelLoads<S> loads{};          // zero when status != kOk
  TruckState<S> equilibrium{};    // body heave/roll/pitch and wheel heights at rest
  std::uint8_t contacts = 0;
  Stability<S> stability{};
  Wrench<S> cg_wrench{};
  Vec3<S> gravity_mps2 = Vec3<S>::Zero();
};

// The CoP comes from the applied loads (identical to the loads' own when the truck
// stands, and still defined, outside the polygon, when it does not).
template <typename S>
TruckAssessment<S> assess_truck(const TruckModel<S>& m, const TruckInputs<S>& in,
                                const StabilityThresholds<S>& thr) {
  TruckAssessment<S> out;
  out.cg_wrench = in.cg_wrench;
  out.gravity_mps2 = in.gravity_mps2;
  QuasiStatic<S> qs;
  out.status = quasi_static(m, in, qs);
  out.loads = qs.loads;
  out.equilibrium = qs.state;
  out.contacts = qs.contacts;
  if (out.status == QuasiStaticStatus::kRejectedInput) {
    out.stability.rejected_input = true;
    out.stability.tip_over = true;
    out.stability.applied_tip_over = true;
    out.stability.tip_over_imminent = true;
    return out;
  }
  S cx = S(0), cy = S(0), total = S(0);
  const bool valid = applied_centre_of_pressure(m, in.cg_wrench, in.gravity_mps2, cx, cy, total);
  // At rest the truck's inertia is zero: the force angle is the applied one, with
  // every edge's angle (the loads are zero when there is no equilibrium).
  Stability<S>& st = out.stability;
  detail::fill_load_measures(m, out.loads, cx, cy, valid, st);
  (void)detail::min_force_angle(detail::applied_edge_force_angles(m, in.cg_wrench, in.gravity_mps2),
                                st.force_angle_rad, st.force_angle_Nrad, st.critical_edge, &st.edge_angle_rad);
  st.tip_over = out.status == QuasiStaticStatus::kTipOver || st.cop_margin_m < S(0) ||
                st.force_angle_Nrad < S(0);
  st.applied_force_angle_Nrad = st.force_angle_Nrad;
  st.applied_force_angle_rad = st.force_angle_rad;
  st.applied_critical_edge = st.critical_edge;
  st.applied_tip_over = st.tip_over;
  detail::fill_imminent(thr, st);
  return out;
}

// Convenience: flat road, the truck's attitude as slope roll and pitch (ISO 8855).
template <typename S>
TruckAssessment<S> assess_truck(const TruckModel<S>& m, const Wrench<S>& cg_wrench,
                                S slope_roll_rad, S slope_pitch_rad,
                                const StabilityThresholds<S>& thr) {
  TruckInputs<S> in;
  in.cg_wrench = cg_wrench;
  in.gravity_mps2 = gravity_in_truck(m.gravity_mps2, slope_roll_rad, slope_pitch_rad);
  return assess_truck(m, in, thr);
}

// Worst case over a set of (CG wrench, gravity) cases. A case is stable when the
// quasi-static solve finds an equilibrium and all three measures are above zero
// (no wheel lifted, CoP inside, positive force angle).
template <typename S>
struct StabilityCheck {
  bool pass = false;
  std::size_t cases = 0;
  std::size_t tip_over_cases = 0;
  std::size_t lifted_wheel_cases = 0;
  std::size_t rejected_cases = 0;
  S worst_min_load_ratio = S(0);
  S worst_cop_margin_m = S(0);
  S worst_force_angle_Nrad = S(0);
  S worst_force_angle_rad = S(0);
  std::size_t worst_case = 0;       // index of the minimum force angle
  Edge critical_edge = Edge::kNone; // its edge
};

namespace detail {

template <typename S>
void start_check(StabilityCheck<S>& c) {
  c = StabilityCheck<S>{};
  c.worst_min_load_ratio = std::numeric_limits<S>::max();
  c.worst_cop_margin_m = std::numeric_limits<S>::max();
  c.worst_force_angle_Nrad = std::numeric_limits<S>::max();
  c.worst_force_angle_rad = std::numeric_limits<S>::max();
}

template <typename S>
void add_case(StabilityCheck<S>& c, const TruckAssessment<S>& a, std::size_t k) {
  ++c.cases;
  if (a.status == QuasiStaticStatus::kRejectedInput) {
    ++c.rejected_cases;
    return;
  }
  if (a.stability.tip_over) ++c.tip_over_cases;
  if (a.status == QuasiStaticStatus::kOk && a.contacts < kCorners) ++c.lifted_wheel_cases;
  if (a.stability.min_load_ratio < c.worst_min_load_ratio) {
    c.worst_min_load_ratio = a.stability.min_load_ratio;
  }
  if (a.stability.cop_margin_m < c.worst_cop_margin_m) c.worst_cop_margin_m = a.stability.cop_margin_m;
  if (a.stability.force_angle_Nrad < c.worst_force_angle_Nrad) {
    c.worst_force_angle_Nrad = a.stability.force_angle_Nrad;
    c.worst_force_angle_rad = a.stability.force_angle_rad;
    c.worst_case = k;
    c.critical_edge = a.stability.critical_edge;
  }
}

template <typename S>
void finish_check(StabilityCheck<S>& c) {
  c.pass = c.cases > 0 && c.rejected_cases == 0 && c.tip_over_cases == 0 &&
           c.worst_min_load_ratio > S(0) && c.worst_cop_margin_m > S(0) &&
           c.worst_force_angle_Nrad > S(0);
}

}  // namespace detail

template <typename S>
StabilityCheck<S> check_stability_cases(const TruckModel<S>& m, const Wrench<S>* cg_wrenches,
                                        const Vec3<S>* gravities_mps2, std::size_t count,
                                        const StabilityThresholds<S>& thr) {
  StabilityCheck<S> c;
  detail::start_check(c);
  for (std::size_t k = 0; k < count; ++k) {
    TruckInputs<S> in;
    in.cg_wrench = cg_wrenches[k];
    in.gravity_mps2 = gravities_mps2[k];
    detail::add_case(c, assess_truck(m, in, thr), k);
  }
  detail::finish_check(c);
  return c;
}

}  // namespace truck
}  // namespace boomrt
