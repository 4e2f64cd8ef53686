#include "swimbench/bench/nodes/channel_prefix.hpp"

#include <cstdlib>
#include <stdexcept>

namespace swimbench::bench::node {
namespace {

std::string& prefix() {
  static std::string p = [] {
    const char* env = std::getenv(kChannelPrefixVariable);
    return env != nullptr && channel_prefix_refusal(env).empty() ? std::string(env) : std::string();
  }();
  return p;
}

}  // namespace

std::string channel_prefix_refusal(std::string_view p) {
  // LCM allows 63 characters in a channel name; our longest is 16 (ACTUATOR_COMMAND).
  if (p.size() > 32) return "a channel prefix has at most 32 characters";
  for (char c : p) {
    const bool ok =
        (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return "a channel prefix has only letters, digits and '_'";
  }
  return "";
}

void set_channel_prefix(const std::string& p) {
  if (const std::string why = channel_prefix_refusal(p); !why.empty())
    throw std::invalid_argument("'" + p + "': " + why);
  prefix() = p;
  ::setenv(kChannelPrefixVariable, p.c_str(), 1);
}

const std::string& channel_prefix() {
  return prefix();
}

std::string check_channel_prefix_environment() {
  const char* env = std::getenv(kChannelPrefixVariable);
  if (env == nullptr) return "";
  const std::string why = channel_prefix_refusal(env);
  return why.empty() ? "" : std::string(kChannelPrefixVariable) + "='" + env + "': " + why;
}

std::string channel(std::string_view name) {
  std::string c = prefix();
  c.append(name);
  return c;
}

}  // namespace swimbench::bench::node
