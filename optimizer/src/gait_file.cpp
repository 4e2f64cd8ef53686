#include "swimbench/optimizer/gait_file.hpp"

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace swimbench::optimizer {

using nlohmann::json;

GaitFileError::GaitFileError(std::string file, std::string field, std::string expected)
    : std::runtime_error(file + ": " + (field.empty() ? std::string() : "field '" + field + "': ") +
                         expected),
      file_(std::move(file)),
      field_(std::move(field)),
      expected_(std::move(expected)) {}

namespace {

struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw GaitFileError(file, field, expected);
  }
  const json& member(const json& obj, const std::string& key, const std::string& field) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(field, "is missing");
    return *it;
  }
  const json& object(const json& v, const std::string& field) const {
    if (!v.is_object()) fail(field, "expected an object, got " + std::string(v.type_name()));
    return v;
  }
  double number(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, "expected a number, got " + std::string(v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(field, "expected a finite number");
    return x;
  }
  std::string string(const json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "expected a string, got " + std::string(v.type_name()));
    return v.get<std::string>();
  }
  std::vector<double> numbers(const json& v, const std::string& field, std::size_t min_size) const {
    if (!v.is_array())
      fail(field, "expected an array of numbers, got " + std::string(v.type_name()));
    if (v.size() < min_size)
      fail(field, "expected at least " + std::to_string(min_size) + " numbers, got " +
                      std::to_string(v.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(number(v[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
};

ShapeMode parse_mode(const Reader& r, const json& v, const std::string& field) {
  r.object(v, field);
  const std::string type = r.string(r.member(v, "type", field + ".type"), field + ".type");
  if (type == "spline") {
    const std::string f = field + ".control_points";
    return ShapeMode::spline(r.numbers(r.member(v, "control_points", f), f, 2));
  }
  if (type == "joint") {
    const std::string f = field + ".s";
    const double s = r.number(r.member(v, "s", f), f);
    if (!(s > 0.0 && s < 1.0))
      r.fail(f, "expected a position strictly inside (0, 1), got " + std::to_string(s));
    return ShapeMode::joint(s);
  }
  if (type == "fourier") {
    const std::string fk = field + ".wavenumber", fp = field + ".phase";
    const json& k = r.member(v, "wavenumber", fk);
    if (!k.is_number_integer() || k.get<long long>() < 1 || k.get<long long>() > 1000)
      r.fail(fk, "expected a positive integer wavenumber");
    const std::string phase = r.string(r.member(v, "phase", fp), fp);
    if (phase != "cos" && phase != "sin")
      r.fail(fp, "expected \"cos\" or \"sin\", got \"" + phase + "\"");
    return ShapeMode::fourier(static_cast<int>(k.get<long long>()),
                              phase == "cos" ? FourierPhase::Cos : FourierPhase::Sin);
  }
  r.fail(field + ".type", "expected \"spline\", \"joint\" or \"fourier\", got \"" + type + "\"");
}

}  // namespace

GaitFile parse_gait_json(const json& doc, const std::string& name) {
  const Reader r{name};
  r.object(doc, "");
  const std::string format = r.string(r.member(doc, "format", "format"), "format");
  if (format != kGaitFormat)
    r.fail("format", std::string("expected \"") + kGaitFormat + "\", got \"" + format + "\"");

  GaitFile out;
  const json& sw = r.object(r.member(doc, "swimmer", "swimmer"), "swimmer");
  const std::string re = r.string(r.member(sw, "re", "swimmer.re"), "swimmer.re");
  if (re == "low") {
    out.fluid.re = Regime::Low;
    if (sw.contains("drag_ratio")) {
      out.fluid.drag_ratio = r.number(sw["drag_ratio"], "swimmer.drag_ratio");
      if (!(out.fluid.drag_ratio > 0.0)) r.fail("swimmer.drag_ratio", "expected a positive number");
    }
  } else if (re == "high") {
    out.fluid.re = Regime::High;
    if (sw.contains("slenderness")) {
      out.fluid.slenderness = r.number(sw["slenderness"], "swimmer.slenderness");
      if (!(out.fluid.slenderness >= 1.0))
        r.fail("swimmer.slenderness", "expected a number >= 1 (length over radius)");
    }
  } else {
    r.fail("swimmer.re", "expected \"low\" or \"high\", got \"" + re + "\"");
  }

  const json& modes = r.member(doc, "modes", "modes");
  if (!modes.is_array() || modes.empty())
    r.fail("modes", "expected a non-empty array of shape modes");
  for (std::size_t i = 0; i < modes.size(); ++i)
    out.modes.push_back(parse_mode(r, modes[i], "modes[" + std::to_string(i) + "]"));

  const json& gait = r.member(doc, "gait", "gait");
  if (!gait.is_array())
    r.fail("gait", "expected an array of rows, got " + std::string(gait.type_name()));
  if (gait.size() != modes.size())
    r.fail("gait", "expected one row per mode (" + std::to_string(modes.size()) + "), got " +
                       std::to_string(gait.size()));
  for (std::size_t i = 0; i < gait.size(); ++i)
    out.gait.push_back(r.numbers(gait[i], "gait[" + std::to_string(i) + "]", 4));
  return out;
}

GaitFile read_gait_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw GaitFileError(name, "", "no such file");
  if (std::filesystem::is_directory(path, ec))
    throw GaitFileError(name, "", "is a directory, expected a gait file");
  std::ifstream in(path);
  if (!in) throw GaitFileError(name, "", "cannot be opened for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  json doc;
  try {
    doc = json::parse(buf.str());
  } catch (const json::exception& e) {  // parse errors and number overflow (1e999)
    throw GaitFileError(name, "", std::string("is not valid JSON (") + e.what() + ")");
  }
  return parse_gait_json(doc, name);
}

json to_json(const GaitFile& f) {
  json doc;
  doc["format"] = kGaitFormat;
  if (f.fluid.re == Regime::Low)
    doc["swimmer"] = {{"re", "low"}, {"drag_ratio", f.fluid.drag_ratio}};
  else
    doc["swimmer"] = {{"re", "high"}, {"slenderness", f.fluid.slenderness}};
  json modes = json::array();
  for (const auto& m : f.modes) {
    switch (m.type()) {
      case ModeType::Spline:
        modes.push_back({{"type", "spline"}, {"control_points", m.control_points()}});
        break;
      case ModeType::Joint:
        modes.push_back({{"type", "joint"}, {"s", *m.joint_position()}});
        break;
      case ModeType::Fourier:
        modes.push_back({{"type", "fourier"},
                         {"wavenumber", m.wavenumber()},
                         {"phase", m.phase() == FourierPhase::Cos ? "cos" : "sin"}});
        break;
    }
  }
  doc["modes"] = modes;
  doc["gait"] = f.gait;
  return doc;
}

void write_json_file(const std::filesystem::path& path, const json& doc) {
  const auto tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out)
      throw std::runtime_error(path.string() +
                               ": cannot write (directory missing or not writable)");
    out << doc.dump(2) << "\n";
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(path.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(path.string() + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace swimbench::optimizer
