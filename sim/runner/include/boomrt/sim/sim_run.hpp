#pragma once
// One closed-loop simulation run, composed of the parts that each do one job:
//   the loop        (closed_loop.hpp)    plant, boom node, tilt sensor, operator and, in
//                                        lockstep, the ECU on one bus, period by period;
//   the recorder    (run_recorder.hpp)   run.csv rows and the --candump capture;
//   the statistics  (run_statistics.hpp) settling, stability minima, fault reactions;
// and after the loop the plots (sim_plots.hpp), summary.json (run_summary.hpp) and the
// digest for people (run_digest.hpp).
#include <atomic>
#include <cstdio>
#include <string>

#include "boomrt/sim/closed_loop.hpp"
#include "boomrt/sim/run_recorder.hpp"
#include "boomrt/sim/run_statistics.hpp"
#include "boomrt/sim/sim_options.hpp"
#include "boomrt/sim/truck_eval.hpp"  // build_truck_model: the truck a run takes

namespace boomrt::cli {

template <int N>
class SimRun final : private PeriodObserver<N> {
 public:
  // The machine, truck and scenario outlive the run.
  SimRun(const LoadedMachine<N>& machine, const truck::TruckModel<double>& truck, const Scenario& scenario,
         const SimOptions& options)
      : o_(options), loop_(machine, truck, scenario, o_), stats_(machine.model, scenario) {}

  // Everything before the loop; false with `error` (configuration, CAN interface, files).
  bool prepare(std::string& error);
  // Runs to the end or until *stop turns true; writes CSV, capture, plots and summary.
  // Returns 0, or 1 when an output could not be written.
  int run(const std::atomic<bool>* stop);
  // A few lines for people: settling, overshoot, error, stability, faults, where the files are.
  void print_digest(std::FILE* out) const;
  // summary.json's text as run() wrote it (empty before).
  const std::string& summary_json() const { return summary_json_; }

 private:
  void on_set_point(double t_s, const VecN<double, N>& target) override;
  void on_tip_request(double t_s, std::size_t index, std::uint8_t sequence) override;
  void on_period(double t_s, const sim::ActuatorCommand<N>& cmd) override;

  SimOptions o_;
  ClosedLoop<N> loop_;
  RunRecorder<N> recorder_{};
  RunStatistics<N> stats_;
  std::string summary_json_;
};

extern template class SimRun<4>;
extern template class SimRun<5>;

}  // namespace boomrt::cli
