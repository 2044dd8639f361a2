#include "dbc_parser.hpp"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace boomrt::test::dbc {

const Signal* Message::signal(const std::string& n) const {
  for (const auto& s : signals) {
    if (s.name == n) return &s;
  }
  return nullptr;
}

const Message* Database::message(const std::string& n) const {
  for (const auto& m : messages) {
    if (m.name == n) return &m;
  }
  return nullptr;
}

namespace {

Message* find_by_id(Database& db, std::uint32_t id) {
  for (auto& m : db.messages) {
    if (m.dbc_id == id) return &m;
  }
  return nullptr;
}

// One statement per line, except that a quoted string (a CM_ comment) may span
// lines: then the following lines join it until the quotes balance.
std::vector<std::pair<int, std::string>> statements(const std::string& text) {
  std::vector<std::pair<int, std::string>> out;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  std::string pending;
  int pending_line = 0;
  bool in_quote = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!in_quote) {
      pending = line;
      pending_line = lineno;
    } else {
      pending += "\n" + line;
    }
    for (char c : line) {
      if (c == '"') in_quote = !in_quote;
    }
    if (!in_quote) out.emplace_back(pending_line, pending);
  }
  if (in_quote) out.emplace_back(pending_line, pending);  // unterminated: reported by the caller
  return out;
}

}  // namespace

bool parse_text(const std::string& text, Database& db, std::string& error) {
  static const std::regex bo_re(R"re(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)re");
  static const std::regex sg_re(
      R"re(^\s*SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(\s*([^,\s]+)\s*,\s*([^)\s]+)\s*\)\s*)re"
      R"re(\[\s*([^|\s]+)\s*\|\s*([^\]\s]+)\s*\]\s*"([^"]*)"\s*(.*)$)re");
  static const std::regex ba_bo_re(R"re(^BA_\s+"(\w+)"\s+BO_\s+(\d+)\s+("?[^";]*"?)\s*;\s*$)re");
  static const std::regex val_re(R"re(^VAL_\s+(\d+)\s+(\w+)\s+(.*);\s*$)re");
  static const std::regex val_pair_re(R"re((-?\d+)\s+"([^"]*)")re");
  static const std::regex cm_db_re(R"re(^CM_\s+"([^"]*)"\s*;\s*$)re");
  static const std::regex cm_bo_re(R"re(^CM_\s+BO_\s+(\d+)\s+"([^"]*)"\s*;\s*$)re");
  static const std::regex bu_re(R"re(^BU_\s*:(.*)$)re");

  Message* current = nullptr;
  for (const auto& [lineno, st] : statements(text)) {
    std::smatch m;
    const auto where = [&, ln = lineno](const std::string& why) {
      error = "line " + std::to_string(ln) + ": " + why;
      return false;
    };
    if (std::regex_match(st, m, bo_re)) {
      Message msg;
      msg.dbc_id = static_cast<std::uint32_t>(std::stoul(m[1]));
      msg.name = m[2];
      msg.dlc = static_cast<unsigned>(std::stoul(m[3]));
      msg.sender = m[4];
      if (find_by_id(db, msg.dbc_id) != nullptr) return where("duplicate message id " + std::string(m[1]));
      db.messages.push_back(msg);
      current = &db.messages.back();
    } else if (st.find("SG_ ") != std::string::npos && st.find("CM_") == std::string::npos) {
      if (!std::regex_match(st, m, sg_re)) return where("malformed SG_: " + st);
      if (current == nullptr) return where("SG_ outside a BO_");
      Signal s;
      s.name = m[1];
      s.start_bit = static_cast<unsigned>(std::stoul(m[2]));
      s.length = static_cast<unsigned>(std::stoul(m[3]));
      s.little_endian = m[4] == "1";
      s.is_signed = m[5] == "-";
      s.factor = std::stod(m[6]);
      s.offset = std::stod(m[7]);
      s.min = std::stod(m[8]);
      s.max = std::stod(m[9]);
      s.unit = m[10];
      if (s.length == 0 || s.length > 64) return where("signal length " + std::string(m[3]));
      if (s.little_endian && s.start_bit + s.length > 64) return where("signal beyond 8 bytes: " + s.name);
      if (current->signal(s.name) != nullptr) return where("duplicate signal " + s.name);
      current->signals.push_back(s);
    } else if (std::regex_match(st, m, ba_bo_re)) {
      Message* msg = find_by_id(db, static_cast<std::uint32_t>(std::stoul(m[2])));
      if (msg == nullptr) return where("BA_ for unknown message " + std::string(m[2]));
      std::string v = m[3];
      if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
      msg->attributes[m[1]] = v;
    } else if (std::regex_match(st, m, val_re)) {
      Message* msg = find_by_id(db, static_cast<std::uint32_t>(std::stoul(m[1])));
      if (msg == nullptr) return where("VAL_ for unknown message " + std::string(m[1]));
      Signal* sig = nullptr;
      for (auto& s : msg->signals) {
        if (s.name == m[2]) sig = &s;
      }
      if (sig == nullptr) return where("VAL_ for unknown signal " + std::string(m[2]));
      const std::string pairs = m[3];
      for (auto it = std::sregex_iterator(pairs.begin(), pairs.end(), val_pair_re);
           it != std::sregex_iterator(); ++it) {
        sig->values[std::stoll((*it)[1])] = (*it)[2];
      }
    } else if (std::regex_match(st, m, cm_bo_re)) {
      Message* msg = find_by_id(db, static_cast<std::uint32_t>(std::stoul(m[1])));
      if (msg == nullptr) return where("CM_ for unknown message " + std::string(m[1]));
      msg->comment = m[2];
    } else if (std::regex_match(st, m, cm_db_re)) {
      db.comment = m[1];
    } else if (std::regex_match(st, m, bu_re)) {
      std::istringstream nodes(m[1]);
      std::string n;
      while (nodes >> n) db.nodes.push_back(n);
    }
    // Everything else (VERSION, NS_, BS_, BA_DEF_, CM_ SG_/BU_) carries nothing the tests read.
  }
  return true;
}

bool parse_file(const std::string& path, Database& out, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot open " + path;
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  if (!parse_text(ss.str(), out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

namespace {
std::uint64_t little_endian_u64(const std::uint8_t* d) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | d[i];
  return v;
}
}  // namespace

std::int64_t raw_value(const Signal& s, const std::uint8_t* data8) {
  const std::uint64_t word = little_endian_u64(data8);
  const std::uint64_t mask = s.length == 64 ? ~0ULL : ((1ULL << s.length) - 1ULL);
  const std::uint64_t u = (word >> s.start_bit) & mask;
  if (s.is_signed && s.length < 64 && ((u >> (s.length - 1)) & 1ULL) != 0) {
    return static_cast<std::int64_t>(u | ~mask);
  }
  return static_cast<std::int64_t>(u);
}

void put_raw_value(const Signal& s, std::int64_t raw, std::uint8_t* data8) {
  std::uint64_t word = little_endian_u64(data8);
  const std::uint64_t mask = s.length == 64 ? ~0ULL : ((1ULL << s.length) - 1ULL);
  word &= ~(mask << s.start_bit);
  word |= (static_cast<std::uint64_t>(raw) & mask) << s.start_bit;
  for (int i = 0; i < 8; ++i) data8[i] = static_cast<std::uint8_t>(word >> (8 * i));
}

std::int64_t raw_min(const Signal& s) {
  return static_cast<std::int64_t>(std::ceil((s.min - s.offset) / s.factor - 1e-9));
}

std::int64_t raw_max(const Signal& s) {
  return static_cast<std::int64_t>(std::floor((s.max - s.offset) / s.factor + 1e-9));
}

}  // namespace boomrt::test::dbc
