#pragma once
// Checked reading of YAML values for the node configurations: every key known, every number in
// its range, the file and key named in the error.
#include <cmath>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "swimbench/bench/plant/config_error.hpp"

namespace swimbench::bench {

struct YamlReader {
  const std::string& file;

  // The file's top node; a file that cannot be read or parsed is refused by name.
  YAML::Node load() const {
    try {
      return YAML::LoadFile(file);
    } catch (const YAML::BadFile&) {
      throw ConfigError(file, "file", "a readable YAML file");
    } catch (const YAML::Exception& e) {
      throw ConfigError(file, "file", std::string("valid YAML (") + e.what() + ")");
    }
  }

  void only(const YAML::Node& n, const std::string& at, const std::set<std::string>& keys) const {
    if (!n.IsMap()) throw ConfigError(file, at.empty() ? "(top)" : at, "a mapping");
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw ConfigError(file, at.empty() ? "(top)" : at, "names as keys, not lists or maps");
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& x : keys) list += (list.empty() ? "" : ", ") + x;
        throw ConfigError(file, (at.empty() ? "" : at + ".") + k,
                          "one of the known keys (" + list + ")");
      }
    }
  }
  // The section under `key` (a mapping); absent, an empty one, so that each of its keys takes
  // its default. (yaml-cpp throws its unnamed InvalidNode for a key looked up in an absent node.)
  YAML::Node section(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node n = parent[key];
    return n ? n : YAML::Node(YAML::NodeType::Map);
  }
  double number(const YAML::Node& n, const std::string& key, double fallback, double lo,
                double hi) const {
    if (!n) return fallback;
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file, key, "a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw ConfigError(file, key,
                        "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }
  bool flag(const YAML::Node& n, const std::string& key, bool fallback) const {
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file, key, "true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key, const std::string& fallback,
                   const std::set<std::string>& allowed) const {
    if (!n) return fallback;
    std::string v;
    try {
      v = n.as<std::string>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file, key, "a string");
    }
    if (!allowed.count(v)) {
      std::string list;
      for (const auto& x : allowed) list += (list.empty() ? "" : " | ") + x;
      throw ConfigError(file, key, list);
    }
    return v;
  }
};

}  // namespace swimbench::bench
