#pragma once
// The default boom and a fixed set of random states shared by the boom benchmarks
// and the instruction counter, so boomrt and KDL see the same inputs.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "shipped_machines.hpp"

namespace boomrt::bench {

constexpr std::size_t kStates = 64;

struct BoomState {
  VecN<double, 5> q, qd, qdd, tau;
};

struct BoomBench {
  ModelParams<double, 5> params{};
  Model<double, 5> model{};
  BoomState states[kStates];
};

inline const BoomBench& boom_bench() {
  static const BoomBench b = [] {
    BoomBench out;
    const config::MachineConfig<5> cfg = test::default_machine();
    out.params = cfg.boom;
    build_model(out.params, out.model);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0, 1), v(-1, 1);
    Data<double, 5> data;
    for (BoomState& s : out.states) {
      for (int i = 0; i < 5; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.q[i] = out.model.q_min[k] + u01(rng) * (out.model.q_max[k] - out.model.q_min[k]);
        s.qd[i] = v(rng);
        s.qdd[i] = 2 * v(rng);
      }
      s.tau = rnea(out.model, data, s.q, s.qd, s.qdd);
    }
    return out;
  }();
  return b;
}

}  // namespace boomrt::bench
