// A minimal JSON emitter for summary.json, check.json and `plugins --json`.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace softafford::core {

/// Builds a JSON document incrementally: begin/end objects and arrays, keys and values.
/// Non-finite numbers are written as null (JSON has no NaN).
class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(double x);
  JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(long long x);
  JsonWriter& value(bool b);
  JsonWriter& null();
  JsonWriter& value(std::optional<double> x) { return x ? value(*x) : null(); }
  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }
  const std::string& str() const { return out_; }
  static std::string escape(const std::string& s);

 private:
  void separator();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace softafford::core
