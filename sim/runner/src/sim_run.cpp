#include "boomrt/sim/sim_run.hpp"

#include "boomrt/sim/atomic_file.hpp"
#include "boomrt/sim/run_digest.hpp"
#include "boomrt/sim/run_summary.hpp"
#include "boomrt/sim/sim_plots.hpp"

namespace boomrt::cli {

template <int N>
bool SimRun<N>::prepare(std::string& error) {
  if (!loop_.prepare(error) || !recorder_.open(loop_, error)) return false;
  loop_.set_capture(recorder_.capture());
  return true;
}

template <int N>
void SimRun<N>::on_set_point(double t_s, const VecN<double, N>& target) {
  stats_.set_point(t_s, target, loop_.sample().q);
}

template <int N>
void SimRun<N>::on_tip_request(double t_s, std::size_t index, std::uint8_t sequence) {
  stats_.tip_request(t_s, index, loop_.scenario().set_points[index], sequence, loop_.reached_tip_m(),
                     loop_.sample().stability.min_load_ratio);
}

template <int N>
void SimRun<N>::on_period(double t_s, const sim::ActuatorCommand<N>& cmd) {
  const Vec3<double> tip = loop_.reached_tip_m();
  recorder_.row(t_s, cmd, loop_, tip);
  stats_.observe(t_s, cmd, loop_.sample(), loop_.telemetry(), loop_.t0_us(), tip);
}

template <int N>
int SimRun<N>::run(const std::atomic<bool>* stop) {
  stats_.start(loop_.sample().qd);
  const LoopOutcome outcome = loop_.run(stop, *this);
  if (!recorder_.finish_csv()) {
    std::fprintf(stderr, "boomrt sim: cannot write %s\n", recorder_.csv_path().c_str());
    return 1;
  }
  loop_.set_capture(nullptr);
  if (!recorder_.finish_capture()) {
    std::fprintf(stderr, "boomrt sim: cannot write %s (--candump)\n", recorder_.capture_path().c_str());
    return 1;
  }
  RunEnd end{outcome.interrupted, outcome.wall_s, {}, recorder_.csv_rows(), recorder_.captured_frames()};
  if (o_.plots && !write_sim_plots(loop_.machine(), o_.out_dir, recorder_.csv_path(), recorder_.csv_header(),
                                   loop_.scenario().name, end.plot_error, stop)) {
    std::fprintf(stderr, "boomrt sim: plots not written: %s\n", end.plot_error.c_str());
  }
  std::string error;
  if (!run_summary_json(loop_, stats_, end, summary_json_, error)) {  // a non-finite result is an error
    std::fprintf(stderr, "boomrt sim: summary.json not written: %s\n", error.c_str());
    return 1;
  }
  const std::string path = o_.out_dir + "/summary.json";
  if (!write_file_atomically(path, summary_json_)) {
    std::fprintf(stderr, "boomrt sim: cannot write %s\n", path.c_str());
    return 1;
  }
  return 0;
}

template <int N>
void SimRun<N>::print_digest(std::FILE* out) const {
  print_run_digest(out, loop_, stats_);
}

template class SimRun<4>;
template class SimRun<5>;

}  // namespace boomrt::cli
