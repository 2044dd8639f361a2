#pragma once
// A small DBC reader for the tests: messages (BO_), signals (SG_), message
// attributes (BA_ ... BO_) and value tables (VAL_). Test code, not part of core:
// it exists so the tests judge the C++ codec by the DBC file a user loads.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace boomrt::test::dbc {

struct Signal {
  std::string name;
  unsigned start_bit = 0;
  unsigned length = 0;
  bool little_endian = true;  // @1 Intel, @0 Motorola
  bool is_signed = false;
  double factor = 1.0;
  double offset = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string unit;
  std::map<std::int64_t, std::string> values;  // VAL_
};

struct Message {
  std::uint32_t dbc_id = 0;   // as written: bit 31 set for a 29-bit id
  std::string name;
  unsigned dlc = 0;
  std::string sender;
  std::vector<Signal> signals;
  std::map<std::string, std::string> attributes;  // BA_ "name" BO_ id value;
  std::string comment;

  bool extended() const { return (dbc_id & 0x80000000U) != 0; }
  std::uint32_t id29() const { return dbc_id & 0x1FFFFFFFU; }
  const Signal* signal(const std::string& n) const;
};

struct Database {
  std::vector<Message> messages;
  std::vector<std::string> nodes;
  std::string comment;  // the database's CM_ "..."
  const Message* message(const std::string& n) const;
};

// Parses a DBC file. On failure returns false and says where and why in `error`.
bool parse_file(const std::string& path, Database& out, std::string& error);
bool parse_text(const std::string& text, Database& out, std::string& error);

// Raw value of a signal in an 8-byte payload (Intel only), sign-extended.
std::int64_t raw_value(const Signal& s, const std::uint8_t* data8);
// Writes a raw value into an 8-byte payload (Intel only).
void put_raw_value(const Signal& s, std::int64_t raw, std::uint8_t* data8);
// Smallest and largest raw value of [min, max].
std::int64_t raw_min(const Signal& s);
std::int64_t raw_max(const Signal& s);

}  // namespace boomrt::test::dbc
