// Writes frames encoded by the C++ codec, with the values that went in, for a
// third-party decoder to check (canmatrix_check.py). For every message of the
// DBC, `count` samples: random raw values the DBC allows (so the expected physical
// values are exact), a random alive counter.
// usage: dump_frames DBC OUT [COUNT]
// line:  <message> <id29 hex> <16 hex data digits> AliveCounter=<c> <signal>=<value> ...
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "dbc_bindings.hpp"
#include "dbc_parser.hpp"

int main(int argc, char** argv) {
  using namespace boomrt;
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s DBC OUT [COUNT]\n", argv[0]);
    return 2;
  }
  const long count = argc == 4 ? std::strtol(argv[3], nullptr, 10) : 200;
  if (count <= 0 || count > 1000000) {
    std::fprintf(stderr, "dump_frames: COUNT must be 1..1000000, got '%s'\n", argv[3]);
    return 2;
  }
  test::dbc::Database db;
  std::string error;
  if (!test::dbc::parse_file(argv[1], db, error)) {
    std::fprintf(stderr, "dump_frames: %s\n", error.c_str());
    return 1;
  }
  std::FILE* out = std::fopen(argv[2], "w");
  if (out == nullptr) {
    std::fprintf(stderr, "dump_frames: cannot write %s\n", argv[2]);
    return 1;
  }
  const auto bindings = test::make_dbc_bindings();
  std::mt19937_64 rng(20261213);
  long lines = 0;
  for (const auto& m : db.messages) {
    const auto it = bindings.find(m.name);
    if (it == bindings.end()) {
      std::fprintf(stderr, "dump_frames: no C++ binding for DBC message %s\n", m.name.c_str());
      std::fclose(out);
      return 1;
    }
    for (long t = 0; t < count; ++t) {
      test::AllValues v;
      std::string values;
      for (const auto& s : m.signals) {
        if (s.name == "CRC" || s.name == "AliveCounter") continue;
        std::int64_t raw;
        if (!s.values.empty()) {
          auto k = s.values.begin();
          std::advance(k, static_cast<long>(rng() % s.values.size()));
          raw = k->first;
        } else {
          std::uniform_int_distribution<std::int64_t> d(test::dbc::raw_min(s), test::dbc::raw_max(s));
          raw = d(rng);
        }
        const double x = static_cast<double>(raw) * s.factor + s.offset;
        it->second.signals.at(s.name).set(v, x);
        char buf[96];
        std::snprintf(buf, sizeof buf, " %s=%.17g", s.name.c_str(), x);
        values += buf;
      }
      const auto counter = static_cast<std::uint8_t>(rng() % 15);
      can::Frame f;
      const can::EncodeStatus st = it->second.encode(v, counter, can::CanAddressing{}, f);
      if (st != can::EncodeStatus::kOk) {
        std::fprintf(stderr, "dump_frames: %s encode: %s\n", m.name.c_str(), can::to_string(st));
        std::fclose(out);
        return 1;
      }
      std::fprintf(out, "%s %08X ", m.name.c_str(), static_cast<unsigned>(f.id));
      for (std::uint8_t b : f.data) std::fprintf(out, "%02X", static_cast<unsigned>(b));
      std::fprintf(out, " AliveCounter=%u%s\n", static_cast<unsigned>(counter), values.c_str());
      ++lines;
    }
  }
  if (std::fclose(out) != 0) return 1;
  std::printf("dump_frames: %ld frames of %zu messages\n", lines, db.messages.size());
  return 0;
}
