// Runs one benchmarked function K times, for instruction counting under callgrind:
// the difference between two runs (K1, K2) divided by K2 - K1 is the cost of one
// call, free of start-up. scripts/bench.sh does this for every function listed here.
//   usage: boomrt-callcount NAME K
// A path entry (path:NAME, ecu_node_paths.hpp) runs its scenario and passes the one
// tick that takes the path through measured_tick(), K-th occurrence (0: the
// scenario's own); scripts/bench.sh counts that function alone
// (callgrind --toggle-collect), which is the tick's cost. "path:list" prints the names.
// path_each:NAME 0 passes every tick that takes the path through measured_tick():
// with callgrind's --dump-after on it each tick is a dump of its own, in order, and
// the costliest dump is the path's worst tick (scripts/bench.sh; it prints the ticks).
// tip_shape_step_worst K passes every step(1) of K tip-shape searches through
// measured_tip_step(); callgrind dumps each (--dump-after) and the costliest is the
// worst step (scripts/bench.sh).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "boom_bench_states.hpp"

#include <cmath>

#include "boomrt/control/replan_search.hpp"
#include "boomrt/machine_file/tip_shape_config.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"
#include "boomrt/ecu/executive.hpp"
#include "ecu_node_bench.hpp"
#include "ecu_node_paths.hpp"

#if BOOMRT_HAVE_KDL
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "kdl_reference.hpp"
#include "shipped_machines.hpp"
#endif

namespace {

volatile double g_sink = 0;

using namespace boomrt;
using namespace boomrt::bench;

// Both wrenches are stored whole, as the ECU does: with one component read, the
// compiler would drop the arithmetic of the others from the inlined wrench code.
Wrench<double> g_mount_wrench, g_cg_wrench;

void run_rnea(long k_calls) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  for (long k = 0; k < k_calls; ++k) {
    const BoomState& s = b.states[static_cast<std::size_t>(k) % kStates];
    g_sink = g_sink + rnea(b.model, data, s.q, s.qd, s.qdd)[1];
    g_mount_wrench = mount_wrench(data);
    g_cg_wrench = cg_wrench(b.model, g_mount_wrench);
  }
}

void run_mass_matrix(long k_calls) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  for (long k = 0; k < k_calls; ++k) {
    g_sink = g_sink + mass_matrix(b.model, data, b.states[static_cast<std::size_t>(k) % kStates].q)(1, 2);
  }
}

void run_forward_dynamics(long k_calls) {
  const BoomBench& b = boom_bench();
  Data<double, 5> data;
  for (long k = 0; k < k_calls; ++k) {
    const BoomState& s = b.states[static_cast<std::size_t>(k) % kStates];
    forward_dynamics(b.model, data, s.q, s.qd, s.tau);
    g_sink = g_sink + data.qdd[0];
  }
}

#if BOOMRT_HAVE_KDL
void run_kdl_rnea(long k_calls) {
  const BoomBench& b = boom_bench();
  KDL::Chain chain = test::kdl_chain(b.params);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -b.params.gravity_mps2));
  KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray q(5), qd(5), qdd(5), tau(5);
  for (long k = 0; k < k_calls; ++k) {
    const BoomState& s = b.states[static_cast<std::size_t>(k) % kStates];
    // Copies are part of the loop for both: boomrt reads the same Eigen vectors.
    q.data = s.q;
    qd.data = s.qd;
    qdd.data = s.qdd;
    solver.CartToJnt(q, qd, qdd, ext, tau);
    g_sink = g_sink + tau(1);
  }
}
#endif

// The executive's tick in RUN over one of three input sets (different poses,
// amplitudes, rates and slopes): the per-tick instruction counts of the sets show
// whether the tick's cost depends on its data.
void run_tick(long k_calls, int set) {
  const BoomBench& b = boom_bench();
  const config::MachineConfig<5> cfg = test::default_machine();
  static truck::TruckModel<double> tm;
  truck::TruckField field;
  truck::build_truck(cfg.truck, tm, &field);
  static ecu::Executive<double, 5> exec;
  const ecu::ExecutiveConfig<double, 5> ecfg = ecu::executive_config_for(b.model, cfg.control.kp, cfg.control.kd);
  exec.configure(b.model, tm, ecfg);
  const double offset[3][5] = {{0.0, 0.26, 0.0, 0.0, 0.0}, {2.0, 0.8, 0.6, 0.9, -0.5}, {4.5, 1.2, 1.0, 0.4, -1.0}};
  const double amp[3] = {0.01, 0.1, 0.3};
  const double freq[3] = {0.2, 1.0, 2.5};
  const double slope[3] = {0.0, 0.05, -0.08};
  ecu::TickInput<double, 5> in;
  ecu::TickOutput<double, 5> out;
  in.slope_roll_rad = slope[set];
  in.slope_pitch_rad = -slope[set];
  // Start-up ticks (INIT -> RUN) are outside the counted difference: both runs do them.
  const long warmup = 100;
  for (long k = 0; k < warmup + k_calls; ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    for (int i = 0; i < 5; ++i) in.q_measured[i] = offset[set][i] + amp[set] * std::sin(freq[set] * t + i);
    in.fresh = control::all_joints<5>();
    in.now_us = static_cast<std::uint64_t>(k) * 1000U;
    if (exec.step(in, out) != ecu::ExecutiveStatus::kOk) std::abort();
    g_sink = g_sink + out.command.effort[1];
  }
}
void run_tick_a(long k) { run_tick(k, 0); }
void run_tick_b(long k) { run_tick(k, 1); }
void run_tick_c(long k) { run_tick(k, 2); }

// The ECU's whole tick (joint-position frames in -> EcuNode step -> frames out) over
// the same three input sets. The telemetry is rate-divided (100 Hz, 10 Hz): over a
// difference of a multiple of 100 ticks it adds the same share to every tick.
void run_ecu_node(long k_calls, int set) {
  const auto bench = std::make_unique<EcuNodeBench>(set);
  const long warmup = 100;  // INIT -> RUN, in both runs
  for (long k = 0; k < warmup + k_calls; ++k) {
    bench->tick(static_cast<std::uint64_t>(k));
    g_sink = g_sink + static_cast<double>(bench->tx().count) + static_cast<double>(bench->tx().frames[0].data[2]);
  }
}
void run_ecu_node_a(long k) { run_ecu_node(k, 0); }
void run_ecu_node_b(long k) { run_ecu_node(k, 1); }
void run_ecu_node_c(long k) { run_ecu_node(k, 2); }

// The replan's whole duration search done at once, as a tick did before it was split:
// the worst case, every candidate checked on every joint (joints 0-3 keep their
// limits on every candidate, joint 4 runs into its upper limit too fast to stop: no
// candidate keeps it; 60 checks, kFound never).
void run_replan_search_at_once(long k_calls) {
  control::ReferenceLimits<double, 5> lim;
  lim.q_min << -0.26, 0.0, -0.235, 0.0, 0.0;
  lim.q_max << 6.45, 1.57, 1.39, 1.2, 1.32;
  lim.qd_max << 0.3, 0.2, 0.25, 0.3, 0.4;
  lim.qdd_max << 0.3, 0.2, 0.3, 0.3, 0.5;
  VecN<double, 5> q0, qd0, qdd0, target;
  q0 << 0.5, 0.5, 0.4, 0.5, 1.30;
  qd0 << 0.05, -0.05, 0.05, 0.05, 0.4;
  qdd0 << 0.01, 0.01, -0.01, 0.01, 0.0;
  target << 0.55, 0.45, 0.45, 0.55, 1.32;
  for (long k = 0; k < k_calls; ++k) {
    double T = 0;
    const auto st = control::search_at_once(lim, q0, qd0, qdd0, target, 1.6 + 1e-9 * static_cast<double>(k % 7), T);
    g_sink = g_sink + T + static_cast<double>(st);
  }
}

// The stability-optimal tip shape (truck/stable_tip_shape.hpp) on the default machine
// at rated load, level ground, for tips the boom reaches with a level platform:
// 8 targets around the truck, 5.5 m from the turntable's axis at 6.5 m height.
struct TipShapeBench {
  config::MachineConfig<5> cfg;
  Model<double, 5> model;
  truck::TruckModel<double> truck;
  truck::StableTipShape<double, 5> search;
  Vec3<double> gravity = Vec3<double>::Zero();
  std::array<Vec3<double>, 8> targets{};
  TipShapeBench() {
    config::ConfigError err;
    if (!config::load_machine<5>(std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml", cfg, err) ||
        !build_model(cfg.boom, model).ok() || truck::build_truck(cfg.truck, truck, nullptr) != truck::BuildStatus::kOk) {
      std::abort();
    }
    if (search.configure(model, truck, cfg.stability, config::tip_shape_config_from(cfg)) != TipChainError::kOk) {
      std::abort();
    }
    gravity = truck::gravity_in_truck(truck.gravity_mps2, 0.0, 0.0);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double a = 2.0 * 3.14159265358979323846 * static_cast<double>(i) / 8.0 + 0.3;
      targets[i] = model.mount_position_m + Vec3<double>(5.5 * std::cos(a), 5.5 * std::sin(a), 0.0);
      targets[i].z() = -truck.cg_height_m + 6.5;
    }
  }
};

TipShapeBench& tip_shape_bench() {
  static TipShapeBench b;
  return b;
}

// One whole search (204 candidates, 252 steps) per call.
void run_tip_shape_search(long k_calls) {
  TipShapeBench& b = tip_shape_bench();
  for (long k = 0; k < k_calls; ++k) {
    const auto& r = b.search.solve(b.targets[static_cast<std::size_t>(k) % 8], b.gravity, VecN<double, 5>::Zero());
    if (r.verdict != truck::TipShapeVerdict::kOk) std::abort();
    g_sink = g_sink + b.search.chosen().min_load_ratio;
  }
}

// What one feasible candidate costs: the closed-form inverse, forward kinematics for
// the clearance, the static RNEA and the truck's quasi-static solve.
void run_tip_shape_scored_candidate(long k_calls) {
  TipShapeBench& b = tip_shape_bench();
  const auto& r = b.search.solve(b.targets[0], b.gravity, VecN<double, 5>::Zero());
  if (r.verdict != truck::TipShapeVerdict::kOk) std::abort();
  const truck::TipShape<double, 5> best = b.search.chosen();
  const Vec3<double> t0 = b.model.R_mount.transpose() * (b.targets[0] - b.model.mount_position_m);
  Data<double, 5> data;
  for (long k = 0; k < k_calls; ++k) {
    VecN<double, 5> q;
    const double s = best.extension_m * (1.0 - 1e-9 * static_cast<double>(k % 3));
    if (b.search.chain().solve(t0, 0.0, s, best.turntable, best.elbow, q) != TipSolveStatus::kOk) std::abort();
    g_sink = g_sink + tip_pose(b.model, data, q).p0_m.z();
    truck::TruckInputs<double> in;
    in.cg_wrench = truck::held_boom_cg_wrench(b.model, data, q, b.gravity);
    in.gravity_mps2 = b.gravity;
    g_sink = g_sink + truck::assess_truck(b.truck, in, b.cfg.stability).stability.min_load_ratio;
  }
}

// What a candidate that is not scored costs (and each bisection step of a boundary
// slot): the closed-form inverse and forward kinematics.
void run_tip_shape_inverse(long k_calls) {
  TipShapeBench& b = tip_shape_bench();
  const Vec3<double> t0 = b.model.R_mount.transpose() * (b.targets[0] - b.model.mount_position_m);
  Data<double, 5> data;
  for (long k = 0; k < k_calls; ++k) {
    VecN<double, 5> q;
    (void)b.search.chain().solve(t0, 0.0, 0.05 * static_cast<double>(k % 24), TurntableBranch::kFront,
                                 ElbowBranch::kDown, q);
    g_sink = g_sink + tip_pose(b.model, data, q).p0_m.z();
  }
}

// One step(1) of a search, the unit the ECU takes a tick. noinline: callgrind toggles
// its collection on this function's entry and exit, and with --dump-after on it
// writes one profile a step.
__attribute__((noinline)) bool measured_tip_step(truck::StableTipShape<double, 5>& search) {
  return search.step(1);
}

// Every step(1) of K whole searches (the 8 targets in turn), each through
// measured_tip_step: under callgrind with --toggle-collect and --dump-after on it,
// each step is a dump of its own and the costliest dump is the worst step
// (scripts/bench.sh). Prints the steps a search took.
void run_tip_shape_step_worst(long k_calls) {
  TipShapeBench& b = tip_shape_bench();
  int steps = 0;
  for (long k = 0; k < k_calls; ++k) {
    if (b.search.begin(b.targets[static_cast<std::size_t>(k) % 8], b.gravity, VecN<double, 5>::Zero()) !=
        truck::TipShapeVerdict::kOk) {
      std::abort();
    }
    steps = 0;
    do {
      ++steps;
    } while (!measured_tip_step(b.search));
    if (steps != b.search.steps_total() || b.search.result().verdict != truck::TipShapeVerdict::kOk) std::abort();
    g_sink = g_sink + b.search.chosen().min_load_ratio;
  }
  std::printf("tip_shape_step_worst: %ld searches of %d steps\n", k_calls, steps);
}

struct Entry {
  const char* name;
  void (*run)(long);
};

const Entry kEntries[] = {
    {"rnea", run_rnea},
    {"mass_matrix", run_mass_matrix},
    {"forward_dynamics", run_forward_dynamics},
    {"tick_a", run_tick_a},
    {"tick_b", run_tick_b},
    {"tick_c", run_tick_c},
    {"ecu_node_a", run_ecu_node_a},
    {"ecu_node_b", run_ecu_node_b},
    {"ecu_node_c", run_ecu_node_c},
    {"replan_search_at_once", run_replan_search_at_once},
    {"tip_shape_search", run_tip_shape_search},
    {"tip_shape_scored_candidate", run_tip_shape_scored_candidate},
    {"tip_shape_inverse", run_tip_shape_inverse},
    {"tip_shape_step_worst", run_tip_shape_step_worst},
#if BOOMRT_HAVE_KDL
    {"kdl_rnea", run_kdl_rnea},
#endif
};

// The one tick a path entry counts (frames in, step, frames out). noinline: callgrind
// toggles its collection on this function's entry and exit.
__attribute__((noinline)) void measured_tick(EcuNodePathBench& bench, std::uint64_t k) {
  bench.tick(k);
  g_sink = g_sink + static_cast<double>(bench.tx().count);
}

int run_path_entry(const char* name, long occurrence) {
  if (std::strcmp(name, "list") == 0) {
    for (const PathScenario& s : path_scenarios()) std::printf("%s\t%s\n", s.name, s.what);
    return 0;
  }
  const PathScenario* found = find_path(name);
  if (found == nullptr) {
    std::fprintf(stderr, "boomrt-callcount: unknown path '%s'\n", name);
    return 2;
  }
  PathScenario s = *found;
  if (occurrence > 0) s.occurrence = static_cast<int>(occurrence);
  const long tick = run_path(s, measured_tick, true);
  if (tick < 0) {
    std::fprintf(stderr, "boomrt-callcount: path '%s' not taken\n", name);
    return 3;
  }
  std::printf("path %s: tick %ld\n", name, tick);
  return 0;
}

int run_path_each_entry(const char* name) {
  const PathScenario* found = find_path(name);
  if (found == nullptr) {
    std::fprintf(stderr, "boomrt-callcount: unknown path '%s'\n", name);
    return 2;
  }
  const std::vector<std::uint64_t> ticks = run_path_each(*found, measured_tick);
  if (ticks.empty()) {
    std::fprintf(stderr, "boomrt-callcount: path '%s' not taken\n", name);
    return 3;
  }
  std::printf("path %s: %zu ticks:", name, ticks.size());
  for (const std::uint64_t k : ticks) std::printf(" %llu", static_cast<unsigned long long>(k));
  std::printf("\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: boomrt-callcount NAME K\nnames:");
    for (const Entry& e : kEntries) std::fprintf(stderr, " %s", e.name);
    std::fprintf(stderr, "\n");
    return 2;
  }
  char* end = nullptr;
  const long k = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || k < 0) {
    std::fprintf(stderr, "boomrt-callcount: K must be a non-negative integer, got '%s'\n", argv[2]);
    return 2;
  }
  if (std::strncmp(argv[1], "path:", 5) == 0) return run_path_entry(argv[1] + 5, k);
  if (std::strncmp(argv[1], "path_each:", 10) == 0) return run_path_each_entry(argv[1] + 10);
  boom_bench();  // set-up outside the counted difference
  tip_shape_bench();
  for (const Entry& e : kEntries) {
    if (std::strcmp(e.name, argv[1]) == 0) {
      e.run(k);
      return 0;
    }
  }
  std::fprintf(stderr, "boomrt-callcount: unknown function '%s'\n", argv[1]);
  return 2;
}
