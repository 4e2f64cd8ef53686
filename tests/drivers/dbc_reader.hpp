#pragma once
// A small reader for the subset of the DBC format docs/swimbench.dbc uses (BO_, SG_ with
// little-endian signals and m/M multiplexing), written for the test so that the check of the
// encoder reads the DBC independently of the code it checks.
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace swimbench::drivers::test {

struct DbcSignal {
  std::string name;
  int start = 0;
  int length = 0;
  bool is_signed = false;
  double scale = 1.0;
  double offset = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string unit;
  bool multiplexor = false;
  int mux_value = -1;  // -1: not multiplexed
};

struct DbcMessage {
  std::uint32_t id = 0;
  std::string name;
  int length = 0;
  std::vector<DbcSignal> signals;
  const DbcSignal& signal(const std::string& n) const {
    for (const auto& s : signals) {
      if (s.name == n) return s;
    }
    throw std::runtime_error("no signal " + n + " in " + name);
  }
};

inline std::map<std::uint32_t, DbcMessage> read_dbc(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::map<std::uint32_t, DbcMessage> messages;
  DbcMessage* current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "BO_") {
      DbcMessage m;
      std::string name;
      ls >> m.id >> name >> m.length;
      m.name = name.substr(0, name.size() - 1);  // drop ':'
      current = &(messages[m.id] = m);
    } else if (tag == "SG_" && current != nullptr) {
      DbcSignal s;
      std::string tok;
      ls >> s.name >> tok;
      if (tok == "M") {
        s.multiplexor = true;
        ls >> tok;
      } else if (tok.size() > 1 && tok[0] == 'm') {
        s.mux_value = std::stoi(tok.substr(1));
        ls >> tok;
      }
      if (tok != ":") throw std::runtime_error("bad SG_ line: " + line);
      std::string layout, factors, range, unit;
      ls >> layout >> factors >> range >> unit;
      // start|length@1+  (scale,offset)  [min|max]  "unit"
      const auto bar = layout.find('|');
      const auto at = layout.find('@');
      s.start = std::stoi(layout.substr(0, bar));
      s.length = std::stoi(layout.substr(bar + 1, at - bar - 1));
      if (layout.substr(at + 1, 1) != "1") throw std::runtime_error("big-endian signal: " + line);
      s.is_signed = layout.back() == '-';
      const auto comma = factors.find(',');
      s.scale = std::stod(factors.substr(1, comma - 1));
      s.offset = std::stod(factors.substr(comma + 1, factors.size() - comma - 2));
      const auto rbar = range.find('|');
      s.min = std::stod(range.substr(1, rbar - 1));
      s.max = std::stod(range.substr(rbar + 1, range.size() - rbar - 2));
      s.unit = unit.substr(1, unit.size() - 2);
      current->signals.push_back(s);
    }
  }
  return messages;
}

// Raw value of a little-endian (Intel) signal.
inline std::int64_t raw_signal(const DbcSignal& s, const std::uint8_t* data) {
  std::uint64_t v = 0;
  for (int b = 0; b < s.length; ++b) {
    const int bit = s.start + b;
    if ((data[bit / 8] >> (bit % 8)) & 1U) v |= 1ULL << b;
  }
  if (s.is_signed && ((v >> (s.length - 1)) & 1U)) {
    return static_cast<std::int64_t>(v) - (1LL << s.length);
  }
  return static_cast<std::int64_t>(v);
}

inline double physical(const DbcSignal& s, const std::uint8_t* data) {
  return static_cast<double>(raw_signal(s, data)) * s.scale + s.offset;
}

}  // namespace swimbench::drivers::test
