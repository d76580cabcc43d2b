#include "vision/core/json_reader.h"

#include <sstream>

#include "vision/core/atomic_file.h"

namespace sv::vision {

Json ToJson(const Eigen::Vector2d& v) { return Json(Json::Array{v.x(), v.y()}); }

Result<Eigen::Vector2d> Vector2FromJson(const Json* j, const std::string& where) {
  if (!j || !j->is_array() || j->as_array().size() != 2 || !j->as_array()[0].is_number() || !j->as_array()[1].is_number())
    return Error{where + ": expected [x, y]"};
  return Eigen::Vector2d(j->as_array()[0].as_number(), j->as_array()[1].as_number());
}

const Json* JsonReader::Field(const Json& obj, const std::string& key, const std::string& where) {
  if (failed()) return nullptr;
  const Json* j = obj.Find(key);
  if (!j) Fail(where + key + ": missing");
  return j;
}

double JsonReader::Number(const Json& obj, const std::string& key, const std::string& where) {
  const Json* j = Field(obj, key, where);
  if (!j) return 0;
  if (!j->is_number()) {
    Fail(where + key + ": expected a number");
    return 0;
  }
  return j->as_number();
}

bool JsonReader::Bool(const Json& obj, const std::string& key, const std::string& where) {
  const Json* j = Field(obj, key, where);
  if (!j) return false;
  if (!j->is_bool()) {
    Fail(where + key + ": expected true or false");
    return false;
  }
  return j->as_bool();
}

std::string JsonReader::String(const Json& obj, const std::string& key, const std::string& where) {
  const Json* j = Field(obj, key, where);
  if (!j) return {};
  if (!j->is_string()) {
    Fail(where + key + ": expected a string");
    return {};
  }
  return j->as_string();
}

Eigen::Vector2d JsonReader::Vec(const Json& obj, const std::string& key, const std::string& where) {
  if (failed()) return {0, 0};
  auto v = Vector2FromJson(obj.Find(key), where + key);
  if (!v) {
    Fail(v.error());
    return {0, 0};
  }
  return v.value();
}

const Json::Array* JsonReader::List(const Json& obj, const std::string& key, const std::string& where) {
  const Json* j = Field(obj, key, where);
  if (!j) return nullptr;
  if (!j->is_array()) {
    Fail(where + key + ": expected a list");
    return nullptr;
  }
  return &j->as_array();
}

void JsonReader::Each(const Json& obj, const std::string& key, const std::function<void(const Json&, const std::string&)>& read) {
  const Json::Array* list = List(obj, key, "");
  if (!list) return;
  for (size_t i = 0; i < list->size() && !failed(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "].";
    if (!(*list)[i].is_object()) return Fail(where + ": expected an object");
    read((*list)[i], where);
  }
}

Status ReadJsonLines(const std::filesystem::path& file, const std::function<Status(const Json&, int line)>& record) {
  auto text = ReadWholeFile(file);
  if (!text) return text.failure();
  std::istringstream lines(text.value());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(n) + ": ";
    auto j = Json::Parse(line);
    if (!j) return Error{where + j.error()};
    if (Status s = record(j.value(), n); !s) return Error{where + s.error()};
  }
  return Ok();
}

}  // namespace sv::vision
