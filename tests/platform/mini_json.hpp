#pragma once
// A small strict JSON reader for checking the tools' output in tests: objects,
// arrays, numbers, strings (simple escapes), true/false/null. parse() returns
// false on any syntax error or trailing text.
#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace boomrt::test {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  bool boolean = false;
  double number = 0;
  std::string text;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  bool has(const std::string& key) const { return type == Type::kObject && object.count(key) != 0; }
  const Json& at(const std::string& key) const { return object.at(key); }
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& s) : s_(s) {}
  bool parse(Json& out) {
    if (!value(out)) return false;
    ws();
    return i_ == s_.size();
  }

 private:
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool lit(const char* w) {
    const std::string word(w);
    if (s_.compare(i_, word.size(), word) != 0) return false;
    i_ += word.size();
    return true;
  }
  bool str(std::string& out) {
    if (i_ >= s_.size() || s_[i_] != '"') return false;
    ++i_;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        if (++i_ >= s_.size()) return false;
      }
      out += s_[i_++];
    }
    if (i_ >= s_.size()) return false;
    ++i_;
    return true;
  }
  bool value(Json& v) {
    ws();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      v.type = Json::Type::kObject;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        ws();
        std::string key;
        if (!str(key)) return false;
        ws();
        if (i_ >= s_.size() || s_[i_++] != ':') return false;
        Json child;
        if (!value(child)) return false;
        v.object[key] = child;
        ws();
        if (i_ >= s_.size()) return false;
        if (s_[i_] == ',') { ++i_; continue; }
        if (s_[i_] == '}') { ++i_; return true; }
        return false;
      }
    }
    if (c == '[') {
      v.type = Json::Type::kArray;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      for (;;) {
        Json child;
        if (!value(child)) return false;
        v.array.push_back(child);
        ws();
        if (i_ >= s_.size()) return false;
        if (s_[i_] == ',') { ++i_; continue; }
        if (s_[i_] == ']') { ++i_; return true; }
        return false;
      }
    }
    if (c == '"') {
      v.type = Json::Type::kString;
      return str(v.text);
    }
    if (lit("true")) { v.type = Json::Type::kBool; v.boolean = true; return true; }
    if (lit("false")) { v.type = Json::Type::kBool; return true; }
    if (lit("null")) { v.type = Json::Type::kNull; return true; }
    const char* start = s_.c_str() + i_;
    char* end = nullptr;
    v.number = std::strtod(start, &end);
    if (end == start) return false;
    v.type = Json::Type::kNumber;
    i_ += static_cast<std::size_t>(end - start);
    return true;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

inline bool parse_json(const std::string& s, Json& out) { return JsonReader(s).parse(out); }

}  // namespace boomrt::test
