// A small ordered JSON value for the report's data files (results.json, plot inputs) and
// the data embedded in index.html. Writing only; numbers keep 17 significant digits.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace nusselt::report {

class Json {
public:
  enum class Kind { null, boolean, number, string, array, object };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : kind_(Kind::boolean), bool_(b) {}
  Json(double d) : kind_(Kind::number), num_(d) {}
  Json(int i) : kind_(Kind::number), num_(i) {}
  Json(int64_t i) : kind_(Kind::number), num_(double(i)) {}
  Json(uint64_t i) : kind_(Kind::number), num_(double(i)) {}
  Json(const char* s) : kind_(Kind::string), str_(s) {}
  Json(std::string s) : kind_(Kind::string), str_(std::move(s)) {}

  static Json array() {
    Json j;
    j.kind_ = Kind::array;
    return j;
  }
  static Json object() {
    Json j;
    j.kind_ = Kind::object;
    return j;
  }
  template <class T>
  static Json array_of(const std::vector<T>& v) {
    Json j = array();
    for (const T& x : v) j.push(Json(x));
    return j;
  }

  Kind kind() const { return kind_; }
  // Arrays: append. Objects: set (insertion order kept; a repeated key replaces).
  Json& push(Json v);
  Json& set(const std::string& key, Json v);
  Json& operator[](const std::string& key); // object member, created as null if absent
  const Json* find(const std::string& key) const;
  size_t size() const { return kind_ == Kind::array ? items_.size() : members_.size(); }
  const Json& at(size_t i) const { return items_.at(i); }
  double number() const { return num_; }
  bool boolean() const { return bool_; }
  const std::string& string() const { return str_; }

  // indent < 0: compact. Non-finite numbers are written as null.
  std::string dump(int indent = -1) const;

private:
  void dump_to(std::string& out, int indent, int depth) const;

  Kind kind_ = Kind::null;
  bool bool_ = false;
  double num_ = 0;
  std::string str_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

// JSON string literal (with quotes) for s.
std::string json_quote(const std::string& s);
// Shortest "%.17g"-style text that round-trips, as JSON writes it.
std::string json_number(double d);

} // namespace nusselt::report
