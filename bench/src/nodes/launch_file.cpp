#include "swimbench/bench/nodes/launch_file.hpp"

#include "swimbench/bench/nodes/channel_prefix.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace swimbench::bench {

LaunchFile read_launch_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not a readable YAML file (" + e.what() + ")");
  }
  if (!root.IsMap() || !root["nodes"] || !root["nodes"].IsSequence() || root["nodes"].size() == 0) {
    throw std::runtime_error(path + ": nodes: expected a non-empty list");
  }
  LaunchFile file;
  if (root["log_dir"]) {
    if (!root["log_dir"].IsScalar() || root["log_dir"].as<std::string>().empty())
      throw std::runtime_error(path + ": log_dir: expected a folder");
    file.log_dir = root["log_dir"].as<std::string>();
  }
  if (root["channel_prefix"]) {
    const YAML::Node p = root["channel_prefix"];
    const std::string why =
        p.IsScalar() ? node::channel_prefix_refusal(p.as<std::string>()) : "expected a word";
    if (!why.empty()) throw std::runtime_error(path + ": channel_prefix: " + why);
    file.channel_prefix = p.as<std::string>();
  }
  for (std::size_t i = 0; i < root["nodes"].size(); ++i) {
    const YAML::Node n = root["nodes"][i];
    const std::string at = path + ": nodes[" + std::to_string(i) + "]";
    LaunchEntry node;
    if (!n.IsMap()) throw std::runtime_error(at + ": expected a mapping (name, command, ...)");
    if (!n["name"] || !n["name"].IsScalar())
      throw std::runtime_error(at + ".name: expected a name");
    node.name = n["name"].as<std::string>();
    if (!n["command"] || !n["command"].IsSequence() || n["command"].size() == 0) {
      throw std::runtime_error(at + ".command: expected a list [program, arguments...]");
    }
    for (const auto& a : n["command"]) {
      if (!a.IsScalar())
        throw std::runtime_error(at + ".command: expected words, not lists or maps");
      node.command.push_back(a.as<std::string>());
    }
    try {
      if (n["restart"]) node.restart = n["restart"].as<bool>();
      if (n["delay"]) node.delay = n["delay"].as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(at + ": restart must be true or false, delay a number of seconds");
    }
    if (!(node.delay >= 0 && node.delay <= 3600))
      throw std::runtime_error(at + ".delay: expected seconds in [0, 3600]");
    file.nodes.push_back(node);
  }
  return file;
}

}  // namespace swimbench::bench
