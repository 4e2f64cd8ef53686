#pragma once
// The one error of every YAML configuration the bench reads (plant, actuate, experiment, launch,
// camera): the file, the key, and what was expected there (formats.md's exit status 2).
#include <stdexcept>
#include <string>

namespace swimbench::bench {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& expected)
      : std::runtime_error(file + ": " + key + ": expected " + expected), key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace swimbench::bench
