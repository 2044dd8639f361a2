#pragma once
// TruckParams -> TruckModel: corner geometry, series rates, the wheel polygon and
// the reference preloads. Four contacts are statically indeterminate, so the
// preloads come from the model's own equilibrium: the springs at free length with
// the truck's weight on level ground, solved by the quasi-static solver.
#include <cmath>

#include "boomrt/truck/model.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/quasi_static.hpp"

namespace boomrt {
namespace truck {

enum class BuildStatus : unsigned char { kOk, kInvalidParams, kNoReferenceEquilibrium };

// Validates params (first bad field in *where) and fills model. On error the
// model is left untouched.
template <typename S>
BuildStatus build_truck(const TruckParams<S>& p, TruckModel<S>& model, TruckField* where) {
  if (check_truck(p, where) != TruckError::kOk) return BuildStatus::kInvalidParams;
  TruckModel<S> m;
  m.params = p;
  const AxleParams<S>* axle[kCorners] = {&p.front, &p.front, &p.rear, &p.rear};
  for (std::size_t i = 0; i < kCorners; ++i) {
    const bool front = i < 2;
    const bool left = (i % 2) == 0;
    const AxleParams<S>& ax = *axle[i];
    m.x_m[i] = front ? p.cg_to_front_axle_m : -p.cg_to_rear_axle_m;
    m.y_m[i] = (left ? S(0.5) : S(-0.5)) * ax.track_m;
    m.unsprung_mass_kg[i] = ax.unsprung_mass_kg;
    m.spring_rate_Npm[i] = ax.spring_rate_Npm;
    m.damping_Nspm[i] = ax.damping_Nspm;
    m.tire_rate_Npm[i] = ax.tire_rate_Npm;
    m.tire_damping_Nspm[i] = ax.tire_damping_Nspm;
    m.series_rate_Npm[i] =
        ax.spring_rate_Npm * ax.tire_rate_Npm / (ax.spring_rate_Npm + ax.tire_rate_Npm);
    m.spring_share[i] = ax.spring_rate_Npm / (ax.spring_rate_Npm + ax.tire_rate_Npm);
    m.unsprung_total_kg += ax.unsprung_mass_kg;
  }
  m.sprung_mass_kg = p.sprung_mass_kg;
  m.roll_inertia_kgm2 = p.roll_inertia_kgm2;
  m.pitch_inertia_kgm2 = p.pitch_inertia_kgm2;
  m.cg_height_m = p.cg_height_m;
  m.vehicle_mass_kg = p.sprung_mass_kg + m.unsprung_total_kg;
  m.gravity_mps2 = p.gravity_mps2;
  for (std::size_t e = 0; e < kEdges; ++e) {
    const std::size_t a = index(edge_start(static_cast<Edge>(e)));
    const std::size_t b = index(edge_end(static_cast<Edge>(e)));
    const S dx = m.x_m[b] - m.x_m[a];
    const S dy = m.y_m[b] - m.y_m[a];
    const S len = std::sqrt(dx * dx + dy * dy);
    // Inside is to the left of a counter-clockwise edge.
    m.edge_normal_x[e] = -dy / len;
    m.edge_normal_y[e] = dx / len;
    m.edge_offset_m[e] = m.edge_normal_x[e] * m.x_m[a] + m.edge_normal_y[e] * m.y_m[a];
  }
  for (std::size_t e = 0; e < kEdges; ++e) {
    const std::size_t a = index(edge_start(static_cast<Edge>(e)));
    const std::size_t b = index(edge_end(static_cast<Edge>(e)));
    const Vec3<S> pa(m.x_m[a], m.y_m[a], -p.cg_height_m);
    const Vec3<S> pb(m.x_m[b], m.y_m[b], -p.cg_height_m);
    const Vec3<S> axis = (pb - pa).normalized();
    const Vec3<S> l = pb - axis.dot(pb) * axis;  // from the CG, normal to the axis
    const S l_norm = l.norm();
    m.tip_axis[e] = axis;
    m.tip_couple_per_Nm[e] = (l / l_norm).cross(axis) / l_norm;
    m.tip_normal_out_m[e] = -(l.x() * m.edge_normal_x[e] + l.y() * m.edge_normal_y[e]);
    m.tip_normal_up_m[e] = l.z();
    for (std::size_t i = 0; i < kCorners; ++i) {
      const bool on_edge = i == a || i == b;
      m.corner_lever_m[e][i] =
          on_edge ? S(0) : m.edge_normal_x[e] * m.x_m[i] + m.edge_normal_y[e] * m.y_m[i] - m.edge_offset_m[e];
    }
  }
  for (std::size_t i = 0; i < kCorners; ++i) {
    m.unsprung_first_moment_kgm += m.unsprung_mass_kg[i] * Vec3<S>(m.x_m[i], m.y_m[i], -p.cg_height_m);
  }
  // Reference: free-length springs and tires (zero preload), level ground, no boom.
  TruckInputs<S> level;
  level.gravity_mps2 = Vec3<S>(S(0), S(0), -p.gravity_mps2);
  const Corners<S> zero{};
  QuasiStatic<S> ref;
  if (detail::solve_quasi_static(m, zero, zero, level, ref) != QuasiStaticStatus::kOk ||
      ref.contacts != kCorners) {
    if (where != nullptr) *where = TruckField::kNone;
    return BuildStatus::kNoReferenceEquilibrium;
  }
  for (std::size_t i = 0; i < kCorners; ++i) {
    const S s = ref.state.heave_m + m.y_m[i] * ref.state.roll_rad - m.x_m[i] * ref.state.pitch_rad;
    m.spring_preload_N[i] = m.spring_rate_Npm[i] * (ref.state.wheel_m[i] - s);
    m.static_load_N[i] = -m.tire_rate_Npm[i] * ref.state.wheel_m[i];
    m.inverse_static_load_perN[i] = S(1) / m.static_load_N[i];
  }
  model = m;
  return BuildStatus::kOk;
}

}  // namespace truck
}  // namespace boomrt
