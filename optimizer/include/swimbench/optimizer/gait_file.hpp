#pragma once
// The swimbench.gait/1 file of formats.md: a design (shape modes) plus a gait.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "swimbench/optimizer/fluid.hpp"
#include "swimbench/optimizer/gait.hpp"
#include "swimbench/optimizer/shape_mode.hpp"

namespace swimbench::optimizer {

// A file that breaks the format: names the file, the field and what was expected.
class GaitFileError : public std::runtime_error {
 public:
  GaitFileError(std::string file, std::string field, std::string expected);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string file_, field_, expected_;
};

struct GaitFile {
  FluidModel fluid;
  Design modes;
  std::vector<std::vector<double>> gait;  // periodic control points, one row per mode
  Gait make_gait() const { return Gait(gait); }
};

inline constexpr const char* kGaitFormat = "swimbench.gait/1";

GaitFile parse_gait_json(const nlohmann::json& doc, const std::string& name);
GaitFile read_gait_file(const std::filesystem::path& path);
nlohmann::json to_json(const GaitFile& file);
// Writes JSON to a temporary file beside `path` and renames it, so a failure leaves no half file.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& doc);

}  // namespace swimbench::optimizer
