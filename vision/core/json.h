#pragma once
// A small JSON value with a strict parser and a writer, for the CLI's --json output and the
// detection/ground-truth files. Objects keep insertion order so output is stable byte for byte.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "vision/core/result.h"

namespace sv::vision {

class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;                                   // null
  Json(std::nullptr_t) {}                             // NOLINT
  Json(bool v) : v_(v) {}                             // NOLINT
  Json(int v) : v_(static_cast<double>(v)) {}         // NOLINT
  Json(int64_t v) : v_(static_cast<double>(v)) {}     // NOLINT
  Json(size_t v) : v_(static_cast<double>(v)) {}      // NOLINT
  Json(double v) : v_(v) {}                           // NOLINT
  Json(const char* v) : v_(std::string(v)) {}         // NOLINT
  Json(std::string v) : v_(std::move(v)) {}           // NOLINT
  Json(Array v) : v_(std::move(v)) {}                 // NOLINT
  Json(Object v) : v_(std::move(v)) {}                // NOLINT
  static Json MakeArray() { return Json(Array{}); }
  static Json MakeObject() { return Json(Object{}); }
  template <typename T>
  static Json ArrayOf(const std::vector<T>& values) {
    Array a;
    a.reserve(values.size());
    for (const T& v : values) a.emplace_back(v);
    return Json(std::move(a));
  }

  bool is_null() const { return std::holds_alternative<std::monostate>(v_); }
  bool is_bool() const { return std::holds_alternative<bool>(v_); }
  bool is_number() const { return std::holds_alternative<double>(v_); }
  bool is_string() const { return std::holds_alternative<std::string>(v_); }
  bool is_array() const { return std::holds_alternative<Array>(v_); }
  bool is_object() const { return std::holds_alternative<Object>(v_); }

  // Typed access; a wrong type is a contract violation (check is_*() or use the Get helpers).
  bool as_bool() const;
  double as_number() const;
  const std::string& as_string() const;
  const Array& as_array() const;
  Array& as_array();
  const Object& as_object() const;
  Object& as_object();

  // Object access: Set replaces or appends; Find returns null when absent.
  Json& Set(const std::string& key, Json value);
  const Json* Find(const std::string& key) const;
  // Array append.
  Json& Push(Json value);

  // Compact (one line) when indent < 0, else pretty with that many spaces.
  std::string Dump(int indent = -1) const;
  static Result<Json> Parse(std::string_view text);

 private:
  void DumpTo(std::string& out, int indent, int depth) const;
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

}  // namespace sv::vision
