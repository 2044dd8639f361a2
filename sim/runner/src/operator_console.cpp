#include "boomrt/sim/operator_console.hpp"

namespace boomrt::cli {

template <int N>
void OperatorConsole<N>::configure(const std::vector<ScenarioSetPoint>& set_points,
                                   const can::CanAddressing& addressing) {
  set_points_ = &set_points;
  addressing_ = addressing;
}

template <int N>
bool OperatorConsole<N>::step(std::uint64_t now_us, double t_s, bool ecu_running, std::optional<Vec>& started,
                              Frames& frames) {
  const std::vector<ScenarioSetPoint>& sps = *set_points_;
  while (next_ < sps.size() && sps[next_].time_s <= t_s + 1e-9) {
    pending_ = next_++;
    have_pending_ = true;
  }
  bool changed = false;
  if (have_pending_ && ecu_running) {
    const ScenarioSetPoint& p = sps[pending_];
    have_pending_ = false;
    Vec target;
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      set_point_.position_rad_or_m[i] = p.q[i];
      target[static_cast<int>(i)] = p.q[i];
    }
    set_point_.move_time_s = p.move_time_s;
    ++set_point_.sequence;
    sending_ = true;
    changed = true;
    started = target;
  }
  if (!sending_ || (!changed && now_us - last_sent_us_ < 100'000)) return false;
  last_sent_us_ = now_us;
  const bool encoded = can::encode_all<typename can::MessageSet<double, N>::SetPoint>(set_point_, counter_, addressing_,
                                                                                      frames) == can::EncodeStatus::kOk;
  if (encoded) ++sent_;
  counter_ = can::next_alive_counter(counter_);
  return encoded;
}

template class OperatorConsole<4>;
template class OperatorConsole<5>;

}  // namespace boomrt::cli
