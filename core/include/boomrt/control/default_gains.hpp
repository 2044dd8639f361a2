#pragma once
// Default controller gains. The paper's (eqs 56-57) for its four joints: turntable,
// lower boom, upper boom, bucket. The default boom adds the prismatic extension
// between upper boom and bucket; its gains are ASSUMED (the paper has none):
//   Kp = 40,000 N/m, Kd = 35,000 N s/m: the same Kp/Kd ~ 1.1 1/s as the paper's joints
//   (so a similar ~1 s dominant time constant), and Kd/m ~ 120 1/s for the ~300 kg
//   (fly section, bucket, payload) it moves.
#include "boomrt/control/joint_control.hpp"

namespace boomrt::control {

template <typename S>
PdGains<S, 4> paper_pd_gains() {
  PdGains<S, 4> g;
  g.kp << S(95000), S(85500), S(62000), S(37000);
  g.kd << S(85500), S(75250), S(66000), S(46500);
  return g;
}

// turntable, lower boom, upper boom, extension, bucket.
template <typename S>
PdGains<S, 5> default_pd_gains() {
  PdGains<S, 5> g;
  g.kp << S(95000), S(85500), S(62000), S(40000), S(37000);
  g.kd << S(85500), S(75250), S(66000), S(35000), S(46500);
  return g;
}

}  // namespace boomrt::control
