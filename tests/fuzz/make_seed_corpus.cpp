// Writes the fuzz target's seed corpus: valid boomrt traffic from the encoder
// (every message, counter sequences with a wrap, a lost and a repeated frame, a
// few foreign frames), one file per scenario, into the directory given.
// usage: make_seed_corpus DIR
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "boomrt/can/message_set.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace boomrt::can;
using Set = MessageSet<double, 5>;

struct Writer {
  std::vector<std::uint8_t> bytes;
  void add(const Frame& f, std::uint16_t dt_us, bool reprotect = false) {
    std::uint8_t r[boomrt::fuzz::kRecordSize];
    boomrt::fuzz::write_record(f, dt_us, reprotect, r);
    bytes.insert(bytes.end(), r, r + boomrt::fuzz::kRecordSize);
  }
  bool save(const std::string& path) const {
    std::FILE* fp = std::fopen(path.c_str(), "wb");
    if (fp == nullptr) return false;
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), fp) == bytes.size();
    return std::fclose(fp) == 0 && ok;
  }
  // Every frame of one sample of M, 10 us apart.
  template <class M>
  void add_sample(const typename M::Value& v, const CanAddressing& a) {
    std::array<Frame, M::kSpec.frames> f{};
    encode_all<M>(v, 0, a, f);
    for (const Frame& x : f) add(x, 10);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const CanAddressing a{};
  int written = 0;
  bool ok = true;
  auto save = [&](const Writer& w, const char* name) {
    ok = w.save(dir + "/" + name) && ok;
    ++written;
  };

  // 1 kHz control traffic through a counter wrap.
  Writer control;
  JointPositions<double, 5> p;
  JointCommands<double, 5> c;
  c.mode = CommandMode::kEffort;
  std::uint8_t counter = 10;
  for (int i = 0; i < 20; ++i) {
    for (std::size_t j = 0; j < 5; ++j) {
      p.position_rad_or_m[j] = 0.01 * i + 0.3 * static_cast<double>(j);
      c.effort_Nm_or_N[j] = 1000.0 * i - 500.0 * static_cast<double>(j);
    }
    std::array<Frame, 3> fp;
    std::array<Frame, 3> fc;
    encode_all<Set::Positions>(p, counter, a, fp);
    encode_all<Set::Commands>(c, counter, a, fc);
    for (const Frame& f : fp) control.add(f, 100);
    for (const Frame& f : fc) control.add(f, 100);
    counter = next_alive_counter(counter);
  }
  save(control, "control_1khz");

  // One of each other message, then a repeat, a lost frame and a corrupt one.
  Writer each;
  Frame f;
  encode<Set::EcuHeartbeat>(Heartbeat{NodeState::kOperational, 1000, kProtocolVersion}, 0, a, f);
  each.add(f, 10);
  encode<Set::BoomHeartbeat>(Heartbeat{NodeState::kOperational, 2000, kProtocolVersion}, 0, a, f);
  each.add(f, 10);
  encode<Set::Status>(ControllerStatus{ControllerMode::kActive, 0, 3}, 0, a, f);
  each.add(f, 10);
  WheelLoads<double> w;
  w.load_N = {14000, 14500, 21000, 0};
  w.lifted = {false, false, false, true};
  encode<Set::Wheels>(w, 0, a, f);
  each.add(f, 10);
  each.add(f, 10);  // repeated
  encode<Set::Wheels>(w, 3, a, f);
  each.add(f, 10);  // two lost
  CgWrench<double> cw;
  cw.force_N = {100, -50, -9806};
  cw.moment_Nm = {-1000, 98066, 20};
  std::array<Frame, 2> fw;
  encode_all<Set::Wrench>(cw, 0, a, fw);
  each.add(fw[0], 10);
  each.add(fw[1], 10);
  encode<Set::Stability>(StabilityMeasures<double>{0.5, 0.4, 0.3, TipEdge::kRear, false}, 0, a, f);
  each.add(f, 10);
  f.data[4] ^= 0x08;
  each.add(f, 10);  // corrupt
  f.data[4] ^= 0x08;
  f.data[1] = static_cast<std::uint8_t>(f.data[1] | 0x0F);
  each.add(f, 10, true);  // counter 15 under a valid CRC
  save(each, "every_message");

  // The operator's set points, the boom's efforts and the ECU's envelope, payload and
  // tip reports: one sample of each, every frame.
  Writer more;
  SetPoint<double, 5> sp;
  sp.position_rad_or_m = {0.5, 0.4, 0.2, 0.3, -0.2};
  sp.move_time_s = 3.0;
  sp.sequence = 7;
  more.add_sample<Set::SetPoint>(sp, a);
  JointEfforts<double, 5> je;
  je.effort_Nm_or_N = {120.0, -35000.0, 9000.0, 800.0, -40.0};
  more.add_sample<Set::Efforts>(je, a);
  TipSetPoint<double> tsp;
  tsp.tip_truck_m = {4.05, 1.63, 5.45};
  tsp.move_time_s = 4.0;
  tsp.sequence = 9;
  more.add_sample<Set::TipSetPoint>(tsp, a);
  TipStatus<double> ts;
  ts.sequence = 9;
  ts.state = TipState::kMoving;
  ts.path = TipPath::kDirect;
  ts.path_meets_warning = true;
  ts.segments_left = 1;
  ts.min_load_ratio = 0.31;
  ts.naive_min_load_ratio = 0.29;
  ts.cop_margin_m = 0.42;
  ts.path_min_margin_m = 0.38;
  more.add_sample<Set::TipStatus>(ts, a);
  EnvelopeStatus<double> es;
  es.set_point_sequence = 7;
  es.velocity_scale = 0.8;
  es.margin_m = 0.35;
  es.margin_predicted_m = 0.3;
  more.add_sample<Set::Envelope>(es, a);
  PayloadEstimate<double> pe;
  pe.valid = true;
  pe.mass_kg = 150.0;
  pe.mass_sigma_kg = 4.0;
  pe.believed_mass_kg = 159.0;
  more.add_sample<Set::Payload>(pe, a);
  save(more, "operator_and_reports");

  // Foreign traffic around one valid frame, and a timeout gap.
  Writer foreign;
  Frame std11;
  std11.id = 0x7DF;
  std11.dlc = 8;
  foreign.add(std11, 5);
  Frame ccvs;
  ccvs.id = 0x18FEF100;
  ccvs.flags = Frame::kExtended;
  ccvs.dlc = 8;
  foreign.add(ccvs, 5);
  Frame err;
  err.id = 0x40;
  err.flags = Frame::kError;
  err.dlc = 8;
  foreign.add(err, 5);
  encode<Set::Status>(ControllerStatus{ControllerMode::kFault, 0xBEEF, 12}, 1, a, f);
  foreign.add(f, 5);
  foreign.add(f, 65535);
  foreign.add(f, 65535);
  save(foreign, "foreign_and_timeout");

  std::printf("make_seed_corpus: %d seed files in %s\n", written, dir.c_str());
  return ok ? 0 : 1;
}
