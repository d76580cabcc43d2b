#pragma once
// Strict reading of the project's JSON files (detections, ground truth, recordings): typed field
// access that stops at the first problem and remembers where it was ("lines[2].a_m: expected
// [x, y]"), and JSON Lines reading that names the file and line of a bad record.
#include <filesystem>
#include <functional>
#include <string>

#include <Eigen/Core>

#include "vision/core/json.h"
#include "vision/core/result.h"

namespace sv::vision {

Json ToJson(const Eigen::Vector2d& v);
Result<Eigen::Vector2d> Vector2FromJson(const Json* j, const std::string& where);

// `where` is the path of `obj` inside the record ("" at the top, "lines[2]." inside a list).
// After the first failure every call returns a default and the first message is kept.
class JsonReader {
 public:
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  void Fail(const std::string& message) {
    if (error_.empty()) error_ = message;
  }

  // The field, or null after recording "<where><key>: missing".
  const Json* Field(const Json& obj, const std::string& key, const std::string& where);
  double Number(const Json& obj, const std::string& key, const std::string& where);
  bool Bool(const Json& obj, const std::string& key, const std::string& where);
  std::string String(const Json& obj, const std::string& key, const std::string& where);
  Eigen::Vector2d Vec(const Json& obj, const std::string& key, const std::string& where);
  const Json::Array* List(const Json& obj, const std::string& key, const std::string& where);
  // Calls read(item, "key[i].") for each object of the list obj[key]; stops at the first failure.
  void Each(const Json& obj, const std::string& key, const std::function<void(const Json&, const std::string&)>& read);

 private:
  std::string error_;
};

// Parses each non-blank line of a JSON Lines file and hands it to `record` with its 1-based line
// number; the first parse or record error is returned as "<file>:<line>: <message>".
Status ReadJsonLines(const std::filesystem::path& file, const std::function<Status(const Json&, int line)>& record);

}  // namespace sv::vision
