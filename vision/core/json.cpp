#include "vision/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sv::vision {

bool Json::as_bool() const { SV_REQUIRE(is_bool(), "not a JSON bool"); return std::get<bool>(v_); }
double Json::as_number() const { SV_REQUIRE(is_number(), "not a JSON number"); return std::get<double>(v_); }
const std::string& Json::as_string() const { SV_REQUIRE(is_string(), "not a JSON string"); return std::get<std::string>(v_); }
const Json::Array& Json::as_array() const { SV_REQUIRE(is_array(), "not a JSON array"); return std::get<Array>(v_); }
Json::Array& Json::as_array() { SV_REQUIRE(is_array(), "not a JSON array"); return std::get<Array>(v_); }
const Json::Object& Json::as_object() const { SV_REQUIRE(is_object(), "not a JSON object"); return std::get<Object>(v_); }
Json::Object& Json::as_object() { SV_REQUIRE(is_object(), "not a JSON object"); return std::get<Object>(v_); }

Json& Json::Set(const std::string& key, Json value) {
  if (is_null()) v_ = Object{};
  Object& o = as_object();
  for (auto& [k, v] : o)
    if (k == key) return v = std::move(value);
  o.emplace_back(key, std::move(value));
  return o.back().second;
}

const Json* Json::Find(const std::string& key) const {
  if (!is_object()) return nullptr;
  for (const auto& [k, v] : as_object())
    if (k == key) return &v;
  return nullptr;
}

Json& Json::Push(Json value) {
  if (is_null()) v_ = Array{};
  Array& a = as_array();
  a.push_back(std::move(value));
  return a.back();
}

namespace {

void DumpString(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void DumpNumber(std::string& out, double v) {
  if (!std::isfinite(v)) {  // JSON has no inf/nan
    out += "null";
    return;
  }
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    out += buf;
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  out += buf;
}

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}

  Result<Json> ParseDocument() {
    Json v;
    if (!ParseValue(v, 0)) return Error{error_};
    SkipSpace();
    if (pos_ != s_.size()) return Fail("unexpected text after the JSON value");
    return v;
  }

 private:
  Error Fail(const std::string& what) {
    // 1-based line and column of pos_.
    size_t line = 1, col = 1;
    for (size_t i = 0; i < pos_ && i < s_.size(); ++i) {
      if (s_[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    error_ = "line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what;
    return Error{error_};
  }
  bool FailB(const std::string& what) { Fail(what); return false; }

  void SkipSpace() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }

  bool ParseValue(Json& out, int depth) {
    if (depth > 200) return FailB("nested too deeply");
    SkipSpace();
    if (pos_ >= s_.size()) return FailB("unexpected end of input");
    const char c = s_[pos_];
    if (c == '{') return ParseObject(out, depth);
    if (c == '[') return ParseArray(out, depth);
    if (c == '"') {
      std::string str;
      if (!ParseString(str)) return false;
      out = Json(std::move(str));
      return true;
    }
    if (s_.compare(pos_, 4, "true") == 0) { pos_ += 4; out = Json(true); return true; }
    if (s_.compare(pos_, 5, "false") == 0) { pos_ += 5; out = Json(false); return true; }
    if (s_.compare(pos_, 4, "null") == 0) { pos_ += 4; out = Json(); return true; }
    if (c == '-' || (c >= '0' && c <= '9')) return ParseNumber(out);
    return FailB(std::string("unexpected character '") + c + "'");
  }

  bool ParseNumber(Json& out) {
    const size_t start = pos_;
    if (s_[pos_] == '-') ++pos_;
    auto digits = [&] { size_t n = 0; while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') { ++pos_; ++n; } return n; };
    if (digits() == 0) return FailB("bad number");
    if (pos_ < s_.size() && s_[pos_] == '.') { ++pos_; if (digits() == 0) return FailB("bad number"); }
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      if (digits() == 0) return FailB("bad number");
    }
    const std::string text(s_.substr(start, pos_ - start));
    const double value = std::strtod(text.c_str(), nullptr);
    // JSON has no infinity: a literal past double's range (1e999) would otherwise become one.
    if (!std::isfinite(value)) return FailB("number " + text + " is out of range");
    out = Json(value);
    return true;
  }

  bool ParseString(std::string& out) {
    ++pos_;  // opening quote
    while (pos_ < s_.size()) {
      const char c = s_[pos_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return FailB("control character in a string");
      if (c != '\\') { out += c; continue; }
      if (pos_ >= s_.size()) break;
      const char e = s_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (pos_ + 4 > s_.size()) return FailB("bad \\u escape");
          const unsigned cp = static_cast<unsigned>(std::strtoul(std::string(s_.substr(pos_, 4)).c_str(), nullptr, 16));
          pos_ += 4;
          if (cp < 0x80) { out += static_cast<char>(cp); }
          else if (cp < 0x800) { out += static_cast<char>(0xC0 | (cp >> 6)); out += static_cast<char>(0x80 | (cp & 0x3F)); }
          else { out += static_cast<char>(0xE0 | (cp >> 12)); out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)); out += static_cast<char>(0x80 | (cp & 0x3F)); }
          break;
        }
        default: return FailB("bad escape in a string");
      }
    }
    return FailB("unterminated string");
  }

  bool ParseArray(Json& out, int depth) {
    ++pos_;
    Json::Array a;
    SkipSpace();
    if (pos_ < s_.size() && s_[pos_] == ']') { ++pos_; out = Json(std::move(a)); return true; }
    while (true) {
      Json v;
      if (!ParseValue(v, depth + 1)) return false;
      a.push_back(std::move(v));
      SkipSpace();
      if (pos_ >= s_.size()) return FailB("unterminated array");
      if (s_[pos_] == ',') { ++pos_; continue; }
      if (s_[pos_] == ']') { ++pos_; break; }
      return FailB("expected ',' or ']'");
    }
    out = Json(std::move(a));
    return true;
  }

  bool ParseObject(Json& out, int depth) {
    ++pos_;
    Json::Object o;
    SkipSpace();
    if (pos_ < s_.size() && s_[pos_] == '}') { ++pos_; out = Json(std::move(o)); return true; }
    while (true) {
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != '"') return FailB("expected a key string");
      std::string key;
      if (!ParseString(key)) return false;
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != ':') return FailB("expected ':'");
      ++pos_;
      Json v;
      if (!ParseValue(v, depth + 1)) return false;
      o.emplace_back(std::move(key), std::move(v));
      SkipSpace();
      if (pos_ >= s_.size()) return FailB("unterminated object");
      if (s_[pos_] == ',') { ++pos_; continue; }
      if (s_[pos_] == '}') { ++pos_; break; }
      return FailB("expected ',' or '}'");
    }
    out = Json(std::move(o));
    return true;
  }

  std::string_view s_;
  size_t pos_ = 0;
  std::string error_;
};

}  // namespace

void Json::DumpTo(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent < 0) return;
    out += '\n';
    out.append(static_cast<size_t>(indent * d), ' ');
  };
  if (is_null()) { out += "null"; return; }
  if (is_bool()) { out += as_bool() ? "true" : "false"; return; }
  if (is_number()) { DumpNumber(out, as_number()); return; }
  if (is_string()) { DumpString(out, as_string()); return; }
  if (is_array()) {
    const Array& a = as_array();
    out += '[';
    for (size_t i = 0; i < a.size(); ++i) {
      if (i) out += indent < 0 ? "," : ",";
      newline(depth + 1);
      a[i].DumpTo(out, indent, depth + 1);
    }
    if (!a.empty()) newline(depth);
    out += ']';
    return;
  }
  const Object& o = as_object();
  out += '{';
  for (size_t i = 0; i < o.size(); ++i) {
    if (i) out += ',';
    newline(depth + 1);
    DumpString(out, o[i].first);
    out += indent < 0 ? ":" : ": ";
    o[i].second.DumpTo(out, indent, depth + 1);
  }
  if (!o.empty()) newline(depth);
  out += '}';
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(out, indent, 0);
  return out;
}

Result<Json> Json::Parse(std::string_view text) { return Parser(text).ParseDocument(); }

}  // namespace sv::vision
