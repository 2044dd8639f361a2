#include "dbc_bindings.hpp"

#include <cmath>
#include <type_traits>

namespace boomrt::test {

namespace {

using namespace boomrt::can;
using Positions = JointPositionsMessage<double, 5>;
using Commands = JointCommandsMessage<double, 5>;
using SetPoints = SetPointMessage<double, 5>;
using Efforts = JointEffortsMessage<double, 5>;

const char* const kJointNames[5] = {"Turntable", "LowerBoom", "UpperBoom", "Extension", "Bucket"};
const char* const kWheelNames[4] = {"FL", "FR", "RL", "RR"};
const char kAxes[3] = {'X', 'Y', 'Z'};


template <class Get, class Set>
SignalBinding bind(Get get, Set set) {
  return SignalBinding{set, get};
}

// A field of a value struct held in AllValues, bound as is (a double), as an enum or
// as an integer (the DBC gives raw numbers), or as a flag.
template <class V, class F>
SignalBinding field(V AllValues::*value, F V::*f) {
  return bind([value, f](const AllValues& v) {
                if constexpr (std::is_enum_v<F>) {
                  return double(static_cast<std::underlying_type_t<F>>((v.*value).*f));
                } else {
                  return double((v.*value).*f);
                }
              },
              [value, f](AllValues& v, double x) {
                if constexpr (std::is_same_v<F, bool>) {
                  (v.*value).*f = x > 0.5;
                } else if constexpr (std::is_floating_point_v<F>) {
                  (v.*value).*f = static_cast<F>(x);
                } else {
                  (v.*value).*f = static_cast<F>(std::lround(x));
                }
              });
}

template <class M, class Member>
MessageBinding message(Member member, unsigned frame) {
  MessageBinding b;
  b.encode = [member, frame](const AllValues& v, std::uint8_t c, const CanAddressing& a, Frame& f) {
    return can::encode<M>(v.*member, frame, c, a, f);
  };
  b.decode = [member](const Frame& f, const CanAddressing& a, AllValues& v, FrameInfo& info) {
    return can::decode<M>(f, a, v.*member, info);
  };
  b.id29 = frame_id(M::kSpec, CanAddressing{}, frame);
  b.data_id = data_id(M::kSpec, frame);
  return b;
}

void add_heartbeat(MessageBinding& b, Heartbeat AllValues::*hb) {
  b.signals["NodeState"] = bind([hb](const AllValues& v) { return double(static_cast<int>((v.*hb).state)); },
                                [hb](AllValues& v, double x) { (v.*hb).state = static_cast<NodeState>(std::lround(x)); });
  b.signals["UptimeMs"] = bind([hb](const AllValues& v) { return double((v.*hb).uptime_ms); },
                               [hb](AllValues& v, double x) { (v.*hb).uptime_ms = static_cast<std::uint32_t>(std::llround(x)); });
  b.signals["ProtocolVersion"] =
      bind([hb](const AllValues& v) { return double((v.*hb).protocol_version); },
           [hb](AllValues& v, double x) { (v.*hb).protocol_version = static_cast<std::uint8_t>(std::lround(x)); });
}

}  // namespace

std::map<std::string, MessageBinding> make_dbc_bindings() {
  std::map<std::string, MessageBinding> out;
  for (unsigned k = 0; k < 3; ++k) {
    MessageBinding p = message<Positions>(&AllValues::positions, k);
    MessageBinding c = message<Commands>(&AllValues::commands, k);
    MessageBinding e = message<Efforts>(&AllValues::efforts, k);
    c.signals["CommandMode"] =
        bind([](const AllValues& v) { return double(static_cast<int>(v.commands.mode)); },
             [](AllValues& v, double x) { v.commands.mode = static_cast<CommandMode>(std::lround(x)); });
    for (unsigned slot = 0; slot < 2; ++slot) {
      const unsigned j = 2 * k + slot;
      if (j >= 5) break;
      p.signals[std::string(kJointNames[j]) + "Position"] =
          bind([j](const AllValues& v) { return v.positions.position_rad_or_m[j]; },
               [j](AllValues& v, double x) { v.positions.position_rad_or_m[j] = x; });
      c.signals[std::string(kJointNames[j]) + "Effort"] =
          bind([j](const AllValues& v) { return v.commands.effort_Nm_or_N[j]; },
               [j](AllValues& v, double x) { v.commands.effort_Nm_or_N[j] = x; });
      e.signals[std::string(kJointNames[j]) + "MeasuredEffort"] =
          bind([j](const AllValues& v) { return v.efforts.effort_Nm_or_N[j]; },
               [j](AllValues& v, double x) { v.efforts.effort_Nm_or_N[j] = x; });
    }
    out["JointPositions" + std::to_string(k)] = p;
    out["JointEfforts" + std::to_string(k)] = e;
    out["JointCommands" + std::to_string(k)] = c;
  }

  MessageBinding w = message<WheelLoadsMessage<double>>(&AllValues::wheels, 0);
  for (unsigned i = 0; i < 4; ++i) {
    w.signals[std::string("Load") + kWheelNames[i]] =
        bind([i](const AllValues& v) { return v.wheels.load_N[i]; },
             [i](AllValues& v, double x) { v.wheels.load_N[i] = x; });
    w.signals[std::string("Lifted") + kWheelNames[i]] =
        bind([i](const AllValues& v) { return v.wheels.lifted[i] ? 1.0 : 0.0; },
             [i](AllValues& v, double x) { v.wheels.lifted[i] = x > 0.5; });
  }
  out["WheelLoads"] = w;

  MessageBinding force = message<CgWrenchMessage<double>>(&AllValues::wrench, 0);
  MessageBinding moment = message<CgWrenchMessage<double>>(&AllValues::wrench, 1);
  for (unsigned i = 0; i < 3; ++i) {
    force.signals[std::string("Force") + kAxes[i]] =
        bind([i](const AllValues& v) { return v.wrench.force_N[i]; },
             [i](AllValues& v, double x) { v.wrench.force_N[i] = x; });
    moment.signals[std::string("Moment") + kAxes[i]] =
        bind([i](const AllValues& v) { return v.wrench.moment_Nm[i]; },
             [i](AllValues& v, double x) { v.wrench.moment_Nm[i] = x; });
  }
  out["CgForce"] = force;
  out["CgMoment"] = moment;

  MessageBinding s = message<StabilityMessage<double>>(&AllValues::stability, 0);
  s.signals["CriticalEdge"] =
      bind([](const AllValues& v) { return double(static_cast<int>(v.stability.critical_edge)); },
           [](AllValues& v, double x) { v.stability.critical_edge = static_cast<TipEdge>(std::lround(x)); });
  s.signals["TipOver"] = bind([](const AllValues& v) { return v.stability.tip_over ? 1.0 : 0.0; },
                              [](AllValues& v, double x) { v.stability.tip_over = x > 0.5; });
  s.signals["MinLoadRatio"] = bind([](const AllValues& v) { return v.stability.min_load_ratio; },
                                   [](AllValues& v, double x) { v.stability.min_load_ratio = x; });
  s.signals["CopMargin"] = bind([](const AllValues& v) { return v.stability.cop_margin_m; },
                                [](AllValues& v, double x) { v.stability.cop_margin_m = x; });
  s.signals["ForceAngle"] = bind([](const AllValues& v) { return v.stability.force_angle_rad; },
                                 [](AllValues& v, double x) { v.stability.force_angle_rad = x; });
  out["Stability"] = s;

  MessageBinding cs = message<ControllerStatusMessage>(&AllValues::status, 0);
  cs.signals["ControllerMode"] =
      bind([](const AllValues& v) { return double(static_cast<int>(v.status.mode)); },
           [](AllValues& v, double x) { v.status.mode = static_cast<ControllerMode>(std::lround(x)); });
  cs.signals["FaultCode"] = bind([](const AllValues& v) { return double(v.status.fault_code); },
                                 [](AllValues& v, double x) { v.status.fault_code = static_cast<std::uint16_t>(std::lround(x)); });
  cs.signals["OverrunCount"] =
      bind([](const AllValues& v) { return double(v.status.overrun_count); },
           [](AllValues& v, double x) { v.status.overrun_count = static_cast<std::uint32_t>(std::llround(x)); });
  out["ControllerStatus"] = cs;

  MessageBinding es = message<EnvelopeStatusMessage<double>>(&AllValues::envelope, 0);
  es.signals["EnvelopeReason"] =
      bind([](const AllValues& v) { return double(static_cast<int>(v.envelope.reason)); },
           [](AllValues& v, double x) { v.envelope.reason = static_cast<EnvelopeState>(std::lround(x)); });
  es.signals["SetPointRefused"] = bind([](const AllValues& v) { return v.envelope.set_point_refused ? 1.0 : 0.0; },
                                       [](AllValues& v, double x) { v.envelope.set_point_refused = x > 0.5; });
  es.signals["SetPointSequence"] =
      bind([](const AllValues& v) { return double(v.envelope.set_point_sequence); },
           [](AllValues& v, double x) { v.envelope.set_point_sequence = static_cast<std::uint8_t>(std::lround(x)); });
  es.signals["VelocityScale"] = bind([](const AllValues& v) { return v.envelope.velocity_scale; },
                                     [](AllValues& v, double x) { v.envelope.velocity_scale = x; });
  es.signals["Margin"] = bind([](const AllValues& v) { return v.envelope.margin_m; },
                              [](AllValues& v, double x) { v.envelope.margin_m = x; });
  es.signals["PredictedMargin"] = bind([](const AllValues& v) { return v.envelope.margin_predicted_m; },
                                       [](AllValues& v, double x) { v.envelope.margin_predicted_m = x; });
  out["EnvelopeStatus"] = es;

  MessageBinding pe = message<PayloadEstimateMessage<double>>(&AllValues::payload, 0);
  pe.signals["PayloadValid"] = bind([](const AllValues& v) { return v.payload.valid ? 1.0 : 0.0; },
                                    [](AllValues& v, double x) { v.payload.valid = x > 0.5; });
  pe.signals["PayloadOverload"] = bind([](const AllValues& v) { return v.payload.overload ? 1.0 : 0.0; },
                                       [](AllValues& v, double x) { v.payload.overload = x > 0.5; });
  pe.signals["PayloadSource"] =
      bind([](const AllValues& v) { return double(static_cast<int>(v.payload.source)); },
           [](AllValues& v, double x) { v.payload.source = static_cast<PayloadSourceCode>(std::lround(x)); });
  pe.signals["PayloadMass"] = bind([](const AllValues& v) { return v.payload.mass_kg; },
                                   [](AllValues& v, double x) { v.payload.mass_kg = x; });
  pe.signals["PayloadMassSigma"] = bind([](const AllValues& v) { return v.payload.mass_sigma_kg; },
                                        [](AllValues& v, double x) { v.payload.mass_sigma_kg = x; });
  pe.signals["BelievedPayloadMass"] = bind([](const AllValues& v) { return v.payload.believed_mass_kg; },
                                           [](AllValues& v, double x) { v.payload.believed_mass_kg = x; });
  out["PayloadEstimate"] = pe;

  MessageBinding sp0 = message<SetPoints>(&AllValues::set_point, 0);
  sp0.signals["ResetRequest"] = bind([](const AllValues& v) { return v.set_point.reset_request ? 1.0 : 0.0; },
                                     [](AllValues& v, double x) { v.set_point.reset_request = x > 0.5; });
  sp0.signals["MoveTime"] = bind([](const AllValues& v) { return v.set_point.move_time_s; },
                                 [](AllValues& v, double x) { v.set_point.move_time_s = x; });
  sp0.signals["Sequence"] =
      bind([](const AllValues& v) { return double(v.set_point.sequence); },
           [](AllValues& v, double x) { v.set_point.sequence = static_cast<std::uint8_t>(std::lround(x)); });
  out["SetPoint0"] = sp0;
  for (unsigned k = 1; k < SetPoints::kSpec.frames; ++k) {
    MessageBinding sp = message<SetPoints>(&AllValues::set_point, k);
    for (unsigned slot = 0; slot < 2; ++slot) {
      const unsigned j = 2 * (k - 1) + slot;
      if (j >= 5) break;
      sp.signals[std::string(kJointNames[j]) + "Target"] =
          bind([j](const AllValues& v) { return v.set_point.position_rad_or_m[j]; },
               [j](AllValues& v, double x) { v.set_point.position_rad_or_m[j] = x; });
    }
    out["SetPoint" + std::to_string(k)] = sp;
  }

  using TipSp = TipSetPointMessage<double>;
  using TipSt = TipStatusMessage<double>;
  const auto tsp = &AllValues::tip_set_point;
  const auto tst = &AllValues::tip_status;
  MessageBinding tsp0 = message<TipSp>(tsp, 0);
  tsp0.signals["TipMode"] = field(tsp, &TipSetPoint<double>::mode);
  tsp0.signals["TipMoveTime"] = field(tsp, &TipSetPoint<double>::move_time_s);
  tsp0.signals["TipSequence"] = field(tsp, &TipSetPoint<double>::sequence);
  out["TipSetPoint0"] = tsp0;
  for (unsigned k = 1; k < TipSp::kSpec.frames; ++k) {
    MessageBinding t = message<TipSp>(tsp, k);
    for (unsigned slot = 0; slot < 2; ++slot) {
      const unsigned i = 2 * (k - 1) + slot;
      if (i >= 3) break;
      t.signals[std::string("Tip") + kAxes[i]] =
          bind([i](const AllValues& v) { return v.tip_set_point.tip_truck_m[i]; },
               [i](AllValues& v, double x) { v.tip_set_point.tip_truck_m[i] = x; });
    }
    out["TipSetPoint" + std::to_string(k)] = t;
  }
  MessageBinding ts0 = message<TipSt>(tst, 0);
  ts0.signals["TipState"] = field(tst, &TipStatus<double>::state);
  ts0.signals["TipPathMeetsWarning"] = field(tst, &TipStatus<double>::path_meets_warning);
  ts0.signals["TipStatusSequence"] = field(tst, &TipStatus<double>::sequence);
  ts0.signals["TipRefusal"] = field(tst, &TipStatus<double>::refusal);
  ts0.signals["TipSegmentsLeft"] = field(tst, &TipStatus<double>::segments_left);
  ts0.signals["TipStatusMode"] = field(tst, &TipStatus<double>::mode);
  ts0.signals["TipPath"] = field(tst, &TipStatus<double>::path);
  ts0.signals["TipMinLoadRatio"] = field(tst, &TipStatus<double>::min_load_ratio);
  out["TipStatus0"] = ts0;
  MessageBinding ts1 = message<TipSt>(tst, 1);
  ts1.signals["TipNaiveMinLoadRatio"] = field(tst, &TipStatus<double>::naive_min_load_ratio);
  ts1.signals["TipCopMargin"] = field(tst, &TipStatus<double>::cop_margin_m);
  ts1.signals["TipPathMinMargin"] = field(tst, &TipStatus<double>::path_min_margin_m);
  out["TipStatus1"] = ts1;

  MessageBinding eh = message<EcuHeartbeatMessage>(&AllValues::ecu_heartbeat, 0);
  add_heartbeat(eh, &AllValues::ecu_heartbeat);
  out["EcuHeartbeat"] = eh;
  MessageBinding bh = message<BoomHeartbeatMessage>(&AllValues::boom_heartbeat, 0);
  add_heartbeat(bh, &AllValues::boom_heartbeat);
  out["BoomHeartbeat"] = bh;
  return out;
}

}  // namespace boomrt::test
