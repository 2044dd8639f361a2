// boom_report: loads a machine file and prints, for the boom at the middle of its
// joint ranges, the joint forces (recursive Newton-Euler), the boom's wrench on the
// truck at the mount and at the truck's CG, and the four wheel loads on level ground.
//   usage: boom_report MACHINE_FILE
#include <cstdio>
#include <string>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/truck/truck.hpp"

namespace {

using namespace boomrt;

void print_vector(const char* name, const Vec3<double>& v) {
  std::printf("%s %.3f %.3f %.3f\n", name, v.x(), v.y(), v.z());
}

template <int N>
int report(const std::string& path) {
  config::MachineConfig<N> machine;
  Model<double, N> model;
  config::ConfigError err;
  if (!config::load_machine<N>(path, machine, err) || !config::build_model_from<N>(machine, model, err)) {
    std::fprintf(stderr, "boom_report: %s\n", err.to_string().c_str());
    return 2;
  }
  truck::TruckModel<double> truck_model;
  if (truck::build_truck(machine.truck, truck_model, nullptr) != truck::BuildStatus::kOk) {
    std::fprintf(stderr, "boom_report: %s: the truck model cannot be built\n", path.c_str());
    return 2;
  }

  VecN<double, N> q = VecN<double, N>::Zero();
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = 0.5 * (model.q_min[k] + model.q_max[k]);
  }
  const VecN<double, N> zero = VecN<double, N>::Zero();

  Data<double, N> data;
  const VecN<double, N> tau = rnea(model, data, q, zero, zero);
  const Wrench<double> mount = mount_wrench(data);
  const Wrench<double> cg = cg_wrench(model, mount);
  const truck::TruckAssessment<double> a = truck::assess_truck(truck_model, cg, 0.0, 0.0, machine.stability);

  std::printf("machine %s (%d joints)\n", path.c_str(), N);
  std::printf("q");
  for (int i = 0; i < N; ++i) std::printf(" %.4f", q[i]);
  std::printf("\ntau");
  for (int i = 0; i < N; ++i) std::printf(" %.3f", tau[i]);
  std::printf("\n");
  print_vector("mount_force_N", mount.force_N);
  print_vector("mount_moment_Nm", mount.moment_Nm);
  print_vector("cg_force_N", cg.force_N);
  print_vector("cg_moment_Nm", cg.moment_Nm);
  std::printf("wheel_loads_N %.1f %.1f %.1f %.1f\n", a.loads.load_N[0], a.loads.load_N[1], a.loads.load_N[2],
              a.loads.load_N[3]);
  std::printf("wheel_load_sum_N %.1f\n", a.loads.load_N[0] + a.loads.load_N[1] + a.loads.load_N[2] + a.loads.load_N[3]);
  // What the wheels must carry: the truck's own weight plus the boom's downward push.
  const truck::TruckParams<double>& p = machine.truck;
  const double truck_mass_kg = p.sprung_mass_kg + 2.0 * (p.front.unsprung_mass_kg + p.rear.unsprung_mass_kg);
  std::printf("weight_N %.1f\n", truck_mass_kg * p.gravity_mps2 - cg.force_N.z());
  std::printf("tip_over %s\n", a.stability.tip_over ? "yes" : "no");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: boom_report MACHINE_FILE\n");
    return 2;
  }
  const std::string path = argv[1];
  int joints = 0;
  config::ConfigError err;
  if (!config::read_joint_count(path, joints, err)) {
    std::fprintf(stderr, "boom_report: %s\n", err.to_string().c_str());
    return 2;
  }
  switch (joints) {
    case 4: return report<4>(path);
    case 5: return report<5>(path);
    default: std::fprintf(stderr, "boom_report: %s: %d joints; boomrt builds booms of 4 or 5\n", path.c_str(), joints);
  }
  return 2;
}
