#include "boomrt/sim/operator_console.hpp"

namespace boomrt::cli {
namespace {

can::TipMode tip_mode(SetPointKind k) {
  switch (k) {
    case SetPointKind::kTipNearest: return can::TipMode::kNearest;
    case SetPointKind::kRebalance: return can::TipMode::kRebalance;
    default: return can::TipMode::kStable;
  }
}

// One sample of Message into out's frames (the alive counter advances either way);
// false when it did not encode.
template <class Message, class Output>
bool encode_into(const typename Message::Value& v, std::uint8_t& counter, const can::CanAddressing& a,
                 std::uint64_t& sent, Output& out) {
  std::array<can::Frame, Message::kSpec.frames> f{};
  const bool ok = can::encode_all<Message>(v, counter, a, f) == can::EncodeStatus::kOk;
  counter = can::next_alive_counter(counter);
  if (!ok) return false;
  ++sent;
  std::copy(f.begin(), f.end(), out.frames.begin());
  out.count = f.size();
  return true;
}

}  // namespace

template <int N>
void OperatorConsole<N>::configure(const std::vector<ScenarioSetPoint>& set_points,
                                   const can::CanAddressing& addressing) {
  set_points_ = &set_points;
  addressing_ = addressing;
}

template <int N>
void OperatorConsole<N>::start(const ScenarioSetPoint& p, std::size_t index, Output& out) {
  if (p.is_tip()) {
    tip_.mode = tip_mode(p.kind);
    for (std::size_t k = 0; k < 3; ++k) tip_.tip_truck_m[k] = p.tip_m[k];  // rebalance: ignored (zeros)
    tip_.move_time_s = p.move_time_s;
    ++tip_.sequence;
    sending_ = Sending::kTipSetPoint;
    out.tip_started = index;
    return;
  }
  Vec target;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    set_point_.position_rad_or_m[i] = p.q[i];
    target[static_cast<int>(i)] = p.q[i];
  }
  set_point_.move_time_s = p.move_time_s;
  ++set_point_.sequence;
  sending_ = Sending::kSetPoint;
  out.started = target;
}

template <int N>
bool OperatorConsole<N>::step(std::uint64_t now_us, double t_s, bool ecu_running, Output& out) {
  out.count = 0;
  const std::vector<ScenarioSetPoint>& sps = *set_points_;
  while (next_ < sps.size() && sps[next_].time_s <= t_s + 1e-9) {
    pending_ = next_++;
    have_pending_ = true;
  }
  bool changed = false;
  if (have_pending_ && ecu_running) {
    have_pending_ = false;
    start(sps[pending_], pending_, out);
    changed = true;
  }
  if (sending_ == Sending::kNothing || (!changed && now_us - last_sent_us_ < 100'000)) return false;
  last_sent_us_ = now_us;
  return sending_ == Sending::kSetPoint
             ? encode_into<typename Set::SetPoint>(set_point_, counter_, addressing_, sent_, out)
             : encode_into<typename Set::TipSetPoint>(tip_, tip_counter_, addressing_, tip_sent_, out);
}

template class OperatorConsole<4>;
template class OperatorConsole<5>;

}  // namespace boomrt::cli
