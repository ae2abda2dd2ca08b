// json_keys.h: reading the keys of a JSON input file, each problem named.
//
// Scene files, camera files and camera path files are all JSON objects whose
// keys are checked one by one; every reader names the file and the key in its
// error, e.g.
//   scene file teapot.json: key 'camera.fov_y' must be a number
// (`kind` is "scene file", "camera file", "path file", ...).
#ifndef LINESPACE_JSON_KEYS_H
#define LINESPACE_JSON_KEYS_H

#include <cmath>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

#include "common/portable/portable.h"

namespace ls {

class KeyReader {
 public:
  KeyReader(std::string kind, std::string file) : kind_(std::move(kind)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  [[noreturn]] void fail_file(const std::string& problem) const;

  // The file's JSON, which must be one object; ls::Error when it is missing,
  // unreadable or not valid JSON.
  nlohmann::json read_object() const;

  // Every key of `object` must be in `allowed`; `prefix` is the path of the object ("camera.").
  void only_keys(const nlohmann::json& object, std::initializer_list<const char*> allowed,
                 const std::string& prefix) const;

  double number(const nlohmann::json& v, const std::string& key) const;
  int integer(const nlohmann::json& v, const std::string& key, int lo, int hi) const;
  std::string string(const nlohmann::json& v, const std::string& key) const;
  // [x, y, z] with each component finite and in [lo, hi].
  ls_vec3f vec3(const nlohmann::json& v, const std::string& key, double lo = -HUGE_VAL, double hi = HUGE_VAL) const;

  const std::string& file() const { return file_; }

 private:
  std::string kind_, file_;
};

}  // namespace ls

#endif
