#pragma once
// A chassis tilt sensor on the truck's bus, as the simulator stands it in: every
// 10 ms (absolute-time slots) it samples the chassis attitude, adds seeded Gaussian
// noise, delays it by whole cycles and sends J1939 SSI2 (can/ssi2.hpp) with both
// figures of merit "fully functional", compensation on and the latency it models.
//
// Truth: the chassis attitude relative to gravity is the ground's slope plus the
// sprung body's lean on its suspension (truck::TruckState roll/pitch, measured from
// the ground). chassis_attitude() adds them: first order, exact for a level ground
// or for one axis; the cross term (slope x lean, both small) is left out.
// boomrt's truck axes are ISO 8855 (z up: roll positive with the left side up,
// pitch positive nose down); SSI2 is SAE J670 (z down: roll positive right side
// down -- the same sign -- and pitch positive nose up), so the pitch is negated on
// the way out.
//
// Defaults are assumptions, not a particular sensor's data sheet: noise 0.01 deg
// (one standard deviation; MEMS inclinometers typically state 0.01-0.1 deg), one
// cycle of latency. The sim runner publishes it on the bus (closed_loop.cpp), with
// the faults of tilt_faults.hpp. Fixed size, no heap.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "boomrt/can/frame.hpp"
#include "boomrt/can/ssi2.hpp"
#include "boomrt/sim/deterministic_rng.hpp"
#include "boomrt/truck/state.hpp"

namespace boomrt::sim {

// Chassis attitude relative to gravity, boomrt's truck axes (ISO 8855).
struct ChassisAttitude {
  double roll_rad = 0.0;   // left side up positive
  double pitch_rad = 0.0;  // nose down positive
};

// The scenario's slope (PlantConfig::slope_roll_rad / slope_pitch_rad) plus the
// sprung body's roll and pitch from the ride state (PlantSample::truck).
inline ChassisAttitude chassis_attitude(double slope_roll_rad, double slope_pitch_rad,
                                        const truck::TruckState<double>& ride) {
  return ChassisAttitude{slope_roll_rad + ride.roll_rad, slope_pitch_rad + ride.pitch_rad};
}

constexpr int kMaxTiltLatencyPeriods = 12;  // 12 x 10 ms: within SSI2's 125 ms latency field

struct TiltSensorConfig {
  std::uint8_t source_address = can::kSsi2DefaultSourceAddress;
  std::uint8_t priority = can::kSsi2DefaultPriority;
  std::uint64_t period_us = can::kSsi2Period_us;
  double noise_std_rad = 0.01 * can::ssi2::kRadPerDeg;  // per axis, per sample
  int latency_periods = 1;                               // 0 .. kMaxTiltLatencyPeriods
  std::uint64_t seed = 1;
};

inline bool valid(const TiltSensorConfig& c) {
  return c.period_us > 0 && std::isfinite(c.noise_std_rad) && c.noise_std_rad >= 0.0 &&
         c.latency_periods >= 0 && c.latency_periods <= kMaxTiltLatencyPeriods && c.priority <= 7;
}

// What an injected fault does to one slot (tilt_faults.hpp fills it from the schedule).
struct TiltFault {
  bool silent = false;          // the slot passes without a frame
  bool not_functional = false;  // the roll figure of merit says "degraded"
  double roll_offset_rad = 0.0; // added to the roll sent (a jump)
};

struct TiltSensorCounters {
  std::uint32_t frames_sent = 0;
  std::uint32_t silenced_slots = 0;    // slots a fault kept silent
  std::uint32_t faulted_frames = 0;    // frames sent with a fault applied
  std::uint32_t encode_saturated = 0;  // an angle beyond SSI2's range (clamped)
  std::uint32_t encode_refused = 0;    // a NaN attitude: nothing sent that slot
  std::uint32_t missed_slots = 0;      // slots that passed between two publish() calls
};

class TiltSensorNode {
 public:
  // Takes a valid configuration (false and unchanged otherwise); the first frame
  // goes out at now_us, the delay line starts full of `initial`, the noise restarts
  // from the seed.
  bool configure(const TiltSensorConfig& c, std::uint64_t now_us,
                 const ChassisAttitude& initial = ChassisAttitude{}) {
    if (!valid(c)) return false;
    config_ = c;
    next_us_ = now_us;
    for (auto& a : delay_) a = initial;
    head_ = 0;
    noise_.seed_with(c.seed);
    counters_ = TiltSensorCounters{};
    return true;
  }

  // Call every control period with the true attitude. When a 10 ms slot has come,
  // samples `truth`, writes this slot's SSI2 frame to `out` (timestamp now_us) and
  // returns true; false (out untouched) otherwise.
  bool publish(std::uint64_t now_us, const ChassisAttitude& truth, can::Frame& out) {
    return publish(now_us, truth, TiltFault{}, out);
  }

  // The same with a fault applied to this slot. A silent slot still samples (the
  // delay line and the noise go on as if it had sent).
  bool publish(std::uint64_t now_us, const ChassisAttitude& truth, const TiltFault& fault, can::Frame& out) {
    if (now_us < next_us_) return false;
    const std::uint64_t behind = (now_us - next_us_) / config_.period_us;
    counters_.missed_slots += static_cast<std::uint32_t>(behind);
    next_us_ += (behind + 1) * config_.period_us;

    delay_[head_] = truth;
    const auto lag = static_cast<std::size_t>(config_.latency_periods);
    const ChassisAttitude& seen = delay_[(head_ + kSlots - lag) % kSlots];
    head_ = (head_ + 1) % kSlots;
    // Two draws every slot, roll then pitch, whatever the noise level.
    const double n_roll = noise_.next();
    const double n_pitch = noise_.next();

    can::SlopeSensor2 v;
    v.roll_rad = seen.roll_rad + config_.noise_std_rad * n_roll + fault.roll_offset_rad;
    v.pitch_rad = -(seen.pitch_rad + config_.noise_std_rad * n_pitch);  // ISO 8855 -> SAE J670
    v.pitch_compensation = can::Compensation::kOn;
    v.roll_compensation = can::Compensation::kOn;
    v.pitch_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    v.roll_figure_of_merit = fault.not_functional ? can::FigureOfMerit::kDegraded : can::FigureOfMerit::kFullyFunctional;
    v.latency_s = latency_s();
    if (fault.silent) {
      ++counters_.silenced_slots;
      return false;
    }
    can::Frame f;
    const can::EncodeStatus st = can::encode_ssi2(v, config_.source_address, config_.priority, f);
    if (st == can::EncodeStatus::kRefusedNaN) {
      ++counters_.encode_refused;
      return false;
    }
    if (st == can::EncodeStatus::kSaturated) ++counters_.encode_saturated;
    f.timestamp_us = now_us;
    out = f;
    ++counters_.frames_sent;
    counters_.faulted_frames += static_cast<std::uint32_t>(fault.not_functional || fault.roll_offset_rad != 0.0);
    return true;
  }

  // The latency the frames state: latency_periods x period, capped at SSI2's 125 ms.
  double latency_s() const {
    const double s = static_cast<double>(config_.latency_periods) *
                     static_cast<double>(config_.period_us) * 1e-6;
    return s < can::ssi2::kLatencyMax_s ? s : can::ssi2::kLatencyMax_s;
  }
  std::uint64_t next_slot_us() const { return next_us_; }
  const TiltSensorConfig& config() const { return config_; }
  const TiltSensorCounters& counters() const { return counters_; }

 private:
  static constexpr std::size_t kSlots = kMaxTiltLatencyPeriods + 1;
  TiltSensorConfig config_{};
  std::array<ChassisAttitude, kSlots> delay_{};
  std::size_t head_ = 0;
  std::uint64_t next_us_ = 0;
  GaussianSource noise_{1};
  TiltSensorCounters counters_{};
};

}  // namespace boomrt::sim
