// json_keys.cpp: see json_keys.h.
#include "common/scene_input/json_keys.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"

namespace ls {

using json = nlohmann::json;

void KeyReader::fail(const std::string& key, const std::string& problem) const {
  throw Error(fmt::format("{} {}: key '{}' {}", kind_, file_, key, problem));
}

void KeyReader::fail_file(const std::string& problem) const { throw Error(fmt::format("{} {}: {}", kind_, file_, problem)); }

json KeyReader::read_object() const {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(file_, ec)) fail_file("not found");
  if (fs::is_directory(file_, ec)) fail_file("is a directory");
  std::ifstream in(file_, std::ios::binary);
  if (!in) fail_file("cannot be opened for reading");
  std::stringstream text;
  text << in.rdbuf();
  json root;
  try {
    root = json::parse(text.str());
  } catch (const json::exception& e) {
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line 3, ..."; a
    // number beyond a double is "[json.exception.out_of_range.406] number overflow parsing '1e400'".
    std::string message = e.what();
    size_t bracket = message.find("] ");
    fail_file("not valid JSON: " + (bracket == std::string::npos ? message : message.substr(bracket + 2)));
  }
  if (!root.is_object()) fail_file("must hold one JSON object { ... }");
  return root;
}

void KeyReader::only_keys(const json& object, std::initializer_list<const char*> allowed,
                          const std::string& prefix) const {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* k) { return it.key() == k; });
    if (!known) {
      std::string list;
      for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(prefix + it.key(), fmt::format("is not a known key (known here: {})", list));
    }
  }
}

double KeyReader::number(const json& v, const std::string& key) const {
  if (!v.is_number()) fail(key, "must be a number");
  double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must be a finite number");
  return d;
}

int KeyReader::integer(const json& v, const std::string& key, int lo, int hi) const {
  if (!v.is_number_integer()) fail(key, "must be an integer");
  long long i = v.is_number_unsigned() ? static_cast<long long>(std::min<uint64_t>(v.get<uint64_t>(), INT64_MAX))
                                       : v.get<long long>();
  if (i < lo || i > hi) fail(key, fmt::format("must be between {} and {} (it is {})", lo, hi, i));
  return static_cast<int>(i);
}

std::string KeyReader::string(const json& v, const std::string& key) const {
  if (!v.is_string()) fail(key, "must be a string");
  std::string s = v.get<std::string>();
  if (s.empty()) fail(key, "must not be empty");
  return s;
}

ls_vec3f KeyReader::vec3(const json& v, const std::string& key, double lo, double hi) const {
  if (!v.is_array() || v.size() != 3 || !std::all_of(v.begin(), v.end(), [](const json& c) { return c.is_number(); }))
    fail(key, "must be an array of 3 numbers");
  double c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = v[k].get<double>();
    if (!std::isfinite(c[k]) || std::fabs(c[k]) > 1e30) fail(key, "must hold finite numbers");
    if (c[k] < lo || c[k] > hi) {
      if (hi == HUGE_VAL) fail(key, fmt::format("must hold numbers of at least {}", lo));
      fail(key, fmt::format("must hold numbers between {} and {}", lo, hi));
    }
  }
  return ls_v3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
}

}  // namespace ls
