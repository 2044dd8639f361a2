#pragma once
// The tools' machine-readable output: a document built as an nlohmann::ordered_json
// (keys stay in the order written) and dumped compact. Numbers are written in the
// shortest form that reads back as the same double, whole ones without a fraction. JSON has no NaN or infinity, so
// a non-finite number is never written: the writer records where it came and
// finish() fails with that place, for the caller to report.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace boomrt::cli {

class JsonWriter {
 public:
  using Json = nlohmann::ordered_json;

  JsonWriter& begin_object() { return open(Json::object()); }
  JsonWriter& end_object() { return close(); }
  JsonWriter& begin_array() { return open(Json::array()); }
  JsonWriter& end_array() { return close(); }

  JsonWriter& key(const std::string& k) {
    pending_key_ = k;
    return *this;
  }
  JsonWriter& value(double v) {
    if (!std::isfinite(v)) {
      if (error_.empty()) error_ = where() + " is not a finite number (" + std::to_string(v) + ")";
      return put(nullptr);  // a placeholder that finish() never lets out
    }
    // A whole number reads as one ("3001", not "3001.0"), as the counters are meant;
    // below 2^53 it is exact either way. -0.0 keeps its sign as a double.
    if (v == std::trunc(v) && std::fabs(v) < 9007199254740992.0 && !(v == 0 && std::signbit(v))) {
      return put(static_cast<std::int64_t>(v));
    }
    return put(v);
  }
  JsonWriter& null() { return put(nullptr); }
  JsonWriter& value(int v) { return put(v); }
  JsonWriter& value(bool v) { return put(v); }
  JsonWriter& value(const std::string& v) { return put(v); }
  JsonWriter& value(const char* v) { return put(std::string(v)); }
  template <typename Range>
  JsonWriter& numbers(const Range& r) {
    begin_array();
    for (const auto& v : r) value(static_cast<double>(v));
    return end_array();
  }

  // The document, or false with `error` naming the first non-finite number.
  bool finish(std::string& out, std::string& error) const {
    if (!error_.empty()) {
      error = error_;
      return false;
    }
    // Invalid UTF-8 (a file name) is replaced rather than thrown on.
    out = root_.dump(-1, ' ', false, Json::error_handler_t::replace);
    return true;
  }
  // The document; empty when finish() would fail.
  std::string str() const {
    std::string out, error;
    return finish(out, error) ? out : std::string();
  }
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  struct Level {
    Json* node;
    std::string name;  // the key or index this level sits at, for messages
  };

  // The place a value goes to, as "key.sub[3]".
  std::string where() const {
    std::string w;
    for (std::size_t i = 1; i < stack_.size(); ++i) w += stack_[i].name;
    if (stack_.empty()) return "the document";
    const Json& top = *stack_.back().node;
    w += top.is_array() ? "[" + std::to_string(top.size()) + "]" : (w.empty() ? "" : ".") + pending_key_;
    return "'" + w + "'";
  }
  Json* insert(Json v, std::string& name) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& top = *stack_.back().node;
    if (top.is_array()) {
      name = "[" + std::to_string(top.size()) + "]";
      top.push_back(std::move(v));
      return &top.back();
    }
    name = (stack_.size() > 1 ? "." : "") + pending_key_;
    Json& slot = top[pending_key_];
    slot = std::move(v);
    return &slot;
  }
  JsonWriter& put(Json v) {
    std::string name;
    insert(std::move(v), name);
    return *this;
  }
  JsonWriter& open(Json v) {
    std::string name;
    // Only the innermost container grows while it is open, so the pointers to
    // its ancestors on the stack stay valid.
    Json* node = insert(std::move(v), name);
    stack_.push_back({node, name});
    return *this;
  }
  JsonWriter& close() {
    if (!stack_.empty()) stack_.pop_back();
    return *this;
  }

  Json root_;
  std::vector<Level> stack_;
  std::string pending_key_;
  std::string error_;
};

}  // namespace boomrt::cli
