#pragma once
// The receiving side of boomrt's E2E protection for one frame identifier: fixed
// state, no heap. Each received frame is classified (AUTOSAR E2E Profile 1's
// classes), and once per control cycle poll() says whether new data arrived and
// whether the message has timed out against absolute time (last OK + timeout).
//
//   delta = (counter - last_counter) mod 15
//   delta == 0                    kRepeated        data not used
//   delta == 1                    kOk
//   1 < delta <= max_delta        kOkSomeLost      data used; delta - 1 frames lost
//   delta > max_delta             kWrongSequence   data not used; the counter is
//                                                  taken as the new reference, so the
//                                                  next consecutive frame is kOk
//   CRC, DLC, id or counter 15    kBadCrc          data not used, state unchanged
// The first valid frame after configure() is kOk.
#include <cstdint>

#include "boomrt/can/e2e_protection.hpp"
#include "boomrt/can/frame.hpp"
#include "boomrt/can/status.hpp"

namespace boomrt::can {

enum class E2EStatus : std::uint8_t {
  kOk = 0,
  kRepeated,
  kOkSomeLost,
  kWrongSequence,
  kBadCrc,       // also wrong DLC, wrong id, invalid counter (see the counters for which)
  kNoNewData,    // poll(): nothing usable since the last poll, not yet timed out
  kTimeout,      // poll(): now_us >= last OK frame time + timeout_us
};

constexpr const char* to_string(E2EStatus s) {
  switch (s) {
    case E2EStatus::kOk: return "ok";
    case E2EStatus::kRepeated: return "repeated";
    case E2EStatus::kOkSomeLost: return "ok-some-lost";
    case E2EStatus::kWrongSequence: return "wrong-sequence";
    case E2EStatus::kBadCrc: return "bad-crc";
    case E2EStatus::kNoNewData: return "no-new-data";
    case E2EStatus::kTimeout: return "timeout";
  }
  return "?";
}

// Data of a frame with this classification may be used.
constexpr bool usable(E2EStatus s) { return s == E2EStatus::kOk || s == E2EStatus::kOkSomeLost; }

struct E2EReceiverConfig {
  std::uint8_t max_delta_counter = 2;  // 1..14: largest jump still accepted as kOkSomeLost
  std::uint64_t timeout_us = 20000;    // no OK frame for this long -> kTimeout
};

// Monotonic counts, one per classification, plus the detail of kBadCrc.
struct E2ECounters {
  std::uint32_t ok = 0;
  std::uint32_t repeated = 0;
  std::uint32_t ok_some_lost = 0;
  std::uint32_t lost_frames = 0;       // sum of (delta - 1) over kOkSomeLost
  std::uint32_t wrong_sequence = 0;
  std::uint32_t bad_crc = 0;           // every kBadCrc classification, of which:
  std::uint32_t crc_mismatch = 0;
  std::uint32_t wrong_dlc = 0;
  std::uint32_t wrong_id = 0;
  std::uint32_t invalid_counter = 0;
  std::uint32_t no_new_data = 0;       // polls
  std::uint32_t timeout = 0;           // polls that found the message timed out
  std::uint32_t timeout_events = 0;    // transitions into timeout
};

class E2EReceiver {
 public:
  E2EReceiver() = default;

  // Sets what to expect and restarts the state: the timeout clock starts at now_us.
  void configure(std::uint32_t id29, std::uint16_t data_id, const E2EReceiverConfig& config,
                 std::uint64_t now_us) {
    id29_ = id29;
    data_id_ = data_id;
    config_ = config;
    if (config_.max_delta_counter < 1) config_.max_delta_counter = 1;
    if (config_.max_delta_counter > kE2eMaxCounter) config_.max_delta_counter = kE2eMaxCounter;
    reset(now_us);
  }

  // Forgets the sequence (the next valid frame is kOk); counters are kept.
  void reset(std::uint64_t now_us) {
    have_counter_ = false;
    last_counter_ = 0;
    last_ok_us_ = now_us;
    fresh_ = false;
    in_timeout_ = false;
  }

  // Checks and classifies a received frame.
  E2EStatus on_frame(const Frame& f, std::uint64_t now_us) {
    return on_checked(e2e_check(f, id29_, data_id_), alive_counter(f), now_us);
  }

  // Classifies a frame whose E2E fields a decoder has already checked (decode<M>'s
  // status and the counter it read).
  E2EStatus on_checked(DecodeStatus check, std::uint8_t counter, std::uint64_t now_us) {
    switch (check) {
      case DecodeStatus::kOk:
      case DecodeStatus::kOutOfRange:
        break;
      case DecodeStatus::kWrongId: return bad(counters_.wrong_id);
      case DecodeStatus::kBadDlc: return bad(counters_.wrong_dlc);
      case DecodeStatus::kBadCrc: return bad(counters_.crc_mismatch);
      case DecodeStatus::kBadCounter: return bad(counters_.invalid_counter);
    }
    if (!have_counter_) return accept(counter, now_us, 1);
    const unsigned delta =
        (static_cast<unsigned>(counter) + kE2eCounterModulus - last_counter_) % kE2eCounterModulus;
    if (delta == 0) {
      ++counters_.repeated;
      return E2EStatus::kRepeated;
    }
    if (delta > config_.max_delta_counter) {
      ++counters_.wrong_sequence;
      last_counter_ = counter;  // resynchronise on the sender's sequence
      return E2EStatus::kWrongSequence;
    }
    return accept(counter, now_us, delta);
  }

  // Once per cycle: kOk when a usable frame arrived since the last poll, kTimeout
  // when now_us has reached last OK + timeout_us, kNoNewData otherwise.
  E2EStatus poll(std::uint64_t now_us) {
    if (fresh_) {
      fresh_ = false;
      return E2EStatus::kOk;
    }
    if (timed_out(now_us)) {
      ++counters_.timeout;
      if (!in_timeout_) ++counters_.timeout_events;
      in_timeout_ = true;
      return E2EStatus::kTimeout;
    }
    ++counters_.no_new_data;
    return E2EStatus::kNoNewData;
  }

  bool timed_out(std::uint64_t now_us) const { return now_us >= deadline_us(); }
  // last OK + timeout, saturating: a timeout of "forever" never wraps to "now".
  std::uint64_t deadline_us() const {
    const std::uint64_t room = ~std::uint64_t{0} - last_ok_us_;
    return config_.timeout_us > room ? ~std::uint64_t{0} : last_ok_us_ + config_.timeout_us;
  }
  std::uint64_t last_ok_us() const { return last_ok_us_; }
  std::uint8_t last_counter() const { return last_counter_; }
  bool has_data() const { return have_counter_; }
  std::uint32_t id29() const { return id29_; }
  std::uint16_t data_id() const { return data_id_; }
  const E2EReceiverConfig& config() const { return config_; }
  const E2ECounters& counters() const { return counters_; }

 private:
  E2EStatus bad(std::uint32_t& detail) {
    ++detail;
    ++counters_.bad_crc;
    return E2EStatus::kBadCrc;
  }

  E2EStatus accept(std::uint8_t counter, std::uint64_t now_us, unsigned delta) {
    have_counter_ = true;
    last_counter_ = counter;
    last_ok_us_ = now_us;
    fresh_ = true;
    in_timeout_ = false;
    if (delta > 1) {
      ++counters_.ok_some_lost;
      counters_.lost_frames += delta - 1U;
      return E2EStatus::kOkSomeLost;
    }
    ++counters_.ok;
    return E2EStatus::kOk;
  }

  std::uint32_t id29_ = 0;
  std::uint16_t data_id_ = 0;
  E2EReceiverConfig config_{};
  E2ECounters counters_{};
  std::uint64_t last_ok_us_ = 0;
  std::uint8_t last_counter_ = 0;
  bool have_counter_ = false;
  bool fresh_ = false;
  bool in_timeout_ = false;
};

}  // namespace boomrt::can
