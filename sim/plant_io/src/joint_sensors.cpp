#include "boomrt/sim/joint_sensors.hpp"

namespace boomrt::sim {

const char* to_string(SensorConfigError e) {
  switch (e) {
    case SensorConfigError::kOk: return "ok";
    case SensorConfigError::kQuantum: return "quantum must be finite and >= 0";
    case SensorConfigError::kNoiseStd: return "noise_std must be finite and >= 0";
    case SensorConfigError::kLatency: return "latency_periods must be 0..64";
  }
  return "?";
}

template class JointSensors<4>;
template class JointSensors<5>;

}  // namespace boomrt::sim
