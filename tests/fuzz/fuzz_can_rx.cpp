// libFuzzer target over boomrt's receive path: the dispatcher (routing, every
// message decoder, E2E receivers, sample assembly), each decoder called directly,
// and a stand-alone E2E receiver. Besides the sanitizers it checks invariants and
// aborts on a violation:
//  - every dispatched frame lands in exactly one counter;
//  - every E2E classification lands in exactly one class counter;
//  - a value a decoder accepted re-encodes without refusal, and decoding that
//    frame gives the same value back (the codec is a fixed point on its range).
#include <cstdio>
#include <cstdlib>

#include "boomrt/can/rx_dispatcher.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace boomrt::can;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invariant violated: %s\n", what);
  std::abort();
}

// Field-wise equality (memcmp would read padding).
template <typename S, int N>
bool same(const JointPositions<S, N>& a, const JointPositions<S, N>& b) {
  return a.position_rad_or_m == b.position_rad_or_m;
}
template <typename S, int N>
bool same(const JointCommands<S, N>& a, const JointCommands<S, N>& b) {
  return a.effort_Nm_or_N == b.effort_Nm_or_N && a.mode == b.mode;
}
template <typename S>
bool same(const WheelLoads<S>& a, const WheelLoads<S>& b) {
  return a.load_N == b.load_N && a.lifted == b.lifted;
}
template <typename S>
bool same(const CgWrench<S>& a, const CgWrench<S>& b) {
  return a.force_N == b.force_N && a.moment_Nm == b.moment_Nm;
}
template <typename S>
bool same(const StabilityMeasures<S>& a, const StabilityMeasures<S>& b) {
  return a.min_load_ratio == b.min_load_ratio && a.cop_margin_m == b.cop_margin_m &&
         a.force_angle_rad == b.force_angle_rad && a.critical_edge == b.critical_edge &&
         a.tip_over == b.tip_over;
}
template <typename S>
bool same(const EnvelopeStatus<S>& a, const EnvelopeStatus<S>& b) {
  return a.reason == b.reason && a.set_point_refused == b.set_point_refused &&
         a.set_point_sequence == b.set_point_sequence && a.velocity_scale == b.velocity_scale &&
         a.margin_m == b.margin_m && a.margin_predicted_m == b.margin_predicted_m;
}
template <typename S>
bool same(const PayloadEstimate<S>& a, const PayloadEstimate<S>& b) {
  return a.valid == b.valid && a.overload == b.overload && a.source == b.source && a.mass_kg == b.mass_kg &&
         a.mass_sigma_kg == b.mass_sigma_kg && a.believed_mass_kg == b.believed_mass_kg;
}
template <typename S, int N>
bool same(const SetPoint<S, N>& a, const SetPoint<S, N>& b) {
  return a.position_rad_or_m == b.position_rad_or_m && a.move_time_s == b.move_time_s && a.sequence == b.sequence &&
         a.reset_request == b.reset_request;
}
template <typename S, int N>
bool same(const JointEfforts<S, N>& a, const JointEfforts<S, N>& b) {
  return a.effort_Nm_or_N == b.effort_Nm_or_N;
}
template <typename S>
bool same(const TipSetPoint<S>& a, const TipSetPoint<S>& b) {
  return a.tip_truck_m == b.tip_truck_m && a.move_time_s == b.move_time_s && a.sequence == b.sequence &&
         a.mode == b.mode;
}
template <typename S>
bool same(const TipStatus<S>& a, const TipStatus<S>& b) {
  return a.sequence == b.sequence && a.mode == b.mode && a.state == b.state && a.refusal == b.refusal &&
         a.path == b.path && a.path_meets_warning == b.path_meets_warning && a.segments_left == b.segments_left &&
         a.min_load_ratio == b.min_load_ratio && a.naive_min_load_ratio == b.naive_min_load_ratio &&
         a.cop_margin_m == b.cop_margin_m && a.path_min_margin_m == b.path_min_margin_m;
}
bool same(const ControllerStatus& a, const ControllerStatus& b) {
  return a.mode == b.mode && a.fault_code == b.fault_code && a.overrun_count == b.overrun_count;
}
bool same(const Heartbeat& a, const Heartbeat& b) {
  return a.state == b.state && a.uptime_ms == b.uptime_ms && a.protocol_version == b.protocol_version;
}

// Decode with M directly; if accepted, re-encode and decode again.
template <class M>
void check_fixed_point(const Frame& f, const CanAddressing& a) {
  typename M::Value v{};
  FrameInfo info;
  const DecodeStatus st = decode<M>(f, a, v, info);
  if (!usable(st)) return;
  Frame again;
  const EncodeStatus es = encode<M>(v, info.frame_index, info.alive_counter, a, again);
  if (es != EncodeStatus::kOk) fail("decoded value does not re-encode cleanly");
  if (again.id != f.id) fail("re-encoded id differs");
  typename M::Value w = v;  // fields of other frames stay as they were
  FrameInfo info2;
  if (decode<M>(again, a, w, info2) != DecodeStatus::kOk) fail("re-encoded frame does not decode");
  if (!same(v, w)) fail("decode(encode(decode(f))) != decode(f)");
  if (info2.alive_counter != info.alive_counter) fail("counter changed");
}

template <typename S, int N>
void check_all_decoders(const Frame& f, const CanAddressing& a) {
  using Set = MessageSet<S, N>;
  check_fixed_point<typename Set::EcuHeartbeat>(f, a);
  check_fixed_point<typename Set::BoomHeartbeat>(f, a);
  check_fixed_point<typename Set::Status>(f, a);
  check_fixed_point<typename Set::Positions>(f, a);
  check_fixed_point<typename Set::Commands>(f, a);
  check_fixed_point<typename Set::Wheels>(f, a);
  check_fixed_point<typename Set::Wrench>(f, a);
  check_fixed_point<typename Set::Stability>(f, a);
  check_fixed_point<typename Set::Envelope>(f, a);
  check_fixed_point<typename Set::Payload>(f, a);
  check_fixed_point<typename Set::SetPoint>(f, a);
  check_fixed_point<typename Set::Efforts>(f, a);
  check_fixed_point<typename Set::TipSetPoint>(f, a);
  check_fixed_point<typename Set::TipStatus>(f, a);
}

std::uint64_t class_sum(const E2ECounters& c) {
  return std::uint64_t{c.ok} + c.repeated + c.ok_some_lost + c.wrong_sequence + c.bad_crc;
}

std::uint64_t detail_sum(const E2ECounters& c) {
  return std::uint64_t{c.crc_mismatch} + c.wrong_dlc + c.wrong_id + c.invalid_counter;
}

std::uint64_t dispatch_sum(const DispatchCounters& c) {
  return std::uint64_t{c.routed} + c.standard_id + c.remote + c.error_frames + c.foreign_pgn +
         c.foreign_source + c.unknown_group;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const CanAddressing addressing{};
  RxDispatcher<double, 5> rx5;
  RxDispatcher<float, 4> rx4;
  rx5.configure(addressing, RxConfig{}, 0);
  rx4.configure(addressing, RxConfig{}, 0);
  E2EReceiver single;
  // The first record's id (if any) is the stand-alone receiver's message.
  const std::uint32_t single_id = size >= boomrt::fuzz::kRecordSize
                                      ? boomrt::fuzz::read_record(data).frame.id
                                      : make_id(2, 0x10, 0x81);
  const auto single_data_id = static_cast<std::uint16_t>(0xFF00U | ((single_id >> 8) & 0xFFU));
  single.configure(single_id, single_data_id, E2EReceiverConfig{3, 5000}, 0);

  std::uint64_t now_us = 0;
  std::uint64_t frames = 0;
  for (std::size_t off = 0; off + boomrt::fuzz::kRecordSize <= size; off += boomrt::fuzz::kRecordSize) {
    const boomrt::fuzz::Record r = boomrt::fuzz::read_record(data + off);
    now_us += r.dt_us;
    ++frames;
    const DispatchResult d5 = rx5.dispatch(r.frame, now_us);
    const DispatchResult d4 = rx4.dispatch(r.frame, now_us);
    if (d5.sample_complete && !usable(d5.e2e)) fail("sample completed by an unusable frame");
    if (d4.sample_complete && !usable(d4.e2e)) fail("sample completed by an unusable frame");
    const E2EStatus s = single.on_frame(r.frame, now_us);
    if (s == E2EStatus::kNoNewData || s == E2EStatus::kTimeout) fail("on_frame returned a poll status");
    check_all_decoders<double, 5>(r.frame, addressing);
    check_all_decoders<float, 4>(r.frame, addressing);
    if ((frames % 4U) == 0) {
      rx5.joint_positions().poll(now_us);
      rx5.joint_commands().poll(now_us);
      rx4.stability().poll(now_us);
      rx5.set_point().poll(now_us);
      rx5.joint_efforts().poll(now_us);
      rx5.tip_set_point().poll(now_us);
      rx4.tip_status().poll(now_us);
      rx4.envelope_status().poll(now_us);
      single.poll(now_us);
    }
  }
  if (rx5.counters().frames != frames || dispatch_sum(rx5.counters()) != frames) {
    fail("dispatcher counters do not add up to the frames dispatched");
  }
  if (dispatch_sum(rx4.counters()) != frames) fail("dispatcher (N=4) counters do not add up");
  if (class_sum(single.counters()) != frames) fail("E2E class counters do not add up");
  if (detail_sum(single.counters()) != single.counters().bad_crc) fail("bad-CRC detail does not add up");
  return 0;
}
