// An experiment directory as Python data: its trials from the trial store (read-only, as
// `swimbench report` reads it) and its summary.
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "module_parts.hpp"
#include "py_json.hpp"
#include "swimbench/bench/trial/trial_store.hpp"

namespace swimbench::python {

namespace py = pybind11;
namespace fs = std::filesystem;
using nlohmann::json;
using swimbench::bench::StoredTrial;

namespace {
[[noreturn]] void not_found(const std::string& what) {
  PyErr_SetString(PyExc_FileNotFoundError, what.c_str());
  throw py::error_already_set();
}

fs::path experiment_dir(py::handle directory) {
  const fs::path dir = py::module_::import("os").attr("fspath")(directory).cast<std::string>();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) not_found(dir.string() + ": no such directory");
  if (!fs::exists(dir / "trials.sqlite", ec))
    throw py::value_error(dir.string() + ": no trials.sqlite, not an experiment directory");
  return dir;
}

py::object summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return py::none();  // a run still going, or stopped before its first summary
  std::stringstream text;
  text << in.rdbuf();
  const json doc = json::parse(text.str(), nullptr, false);
  if (doc.is_discarded()) throw py::value_error((dir / "summary.json").string() + ": not JSON");
  return from_json(doc);
}

py::dict trial_dict(const StoredTrial& t, bool with_details) {
  py::dict d;
  d["trial"] = t.index;
  d["kind"] = describe(t.kind);
  d["parameters"] = to_array(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
      t.parameters.data(), static_cast<Eigen::Index>(t.parameters.size()))));
  d["started"] = t.started_s;
  d["finished"] = t.finished_s;
  d["valid"] = t.valid;
  d["reason"] = t.reason;
  d["displacement"] = t.displacement;
  d["cost"] = t.cost;
  d["efficiency"] = t.efficiency;
  d["truth_displacement"] = t.truth_displacement;
  d["predicted"] = t.predicted_efficiency;
  const json details = json::parse(t.details, nullptr, false);
  if (with_details) d["details"] = details.is_discarded() ? py::none() : from_json(details);
  // Both objectives of every trial, flat, for tables.
  // A store of another version may lack them, or hold something else there: NaN then.
  auto number = [&](const char* objective, const char* key) {
    const json::json_pointer at("/objectives/" + std::string(objective) + "/" + key);
    return details.contains(at) && details[at].is_number() ? details[at].get<double>() : NAN;
  };
  d["geometric_efficiency"] = number("geometric", "efficiency");
  d["energy_efficiency"] = number("energy", "efficiency");
  d["energy_per_cycle_j"] = number("energy", "energy_per_cycle_j");
  return d;
}

py::list trials(const fs::path& dir, bool with_details) {
  std::vector<StoredTrial> stored;
  try {
    stored = bench::TrialStore::read_only((dir / "trials.sqlite").string()).trials();
  } catch (const bench::TrialStoreError& e) {
    throw py::value_error(e.what());
  }
  py::list out;
  for (const auto& t : stored) out.append(trial_dict(t, with_details));
  return out;
}
}  // namespace

void add_experiment_functions(py::module_& m) {
  m.def(
      "read_experiment",
      [](py::handle directory) {
        const fs::path dir = experiment_dir(directory);
        py::dict out;
        out["directory"] = dir.string();
        out["summary"] = summary(dir);
        out["trials"] = trials(dir, true);
        return out;
      },
      py::arg("directory"),
      "An experiment directory: {'directory', 'summary' (summary.json, or None), 'trials' (one "
      "dict per stored trial, the store's columns, its details, both objectives)}.");
  m.def(
      "trials_frame",
      [](py::handle directory) {
        const fs::path dir = experiment_dir(directory);
        py::module_ pandas;
        try {
          pandas = py::module_::import("pandas");
        } catch (const py::error_already_set&) {
          throw py::import_error("trials_frame needs pandas (Debian: python3-pandas)");
        }
        return pandas.attr("DataFrame")(trials(dir, false)).attr("set_index")("trial");
      },
      py::arg("directory"),
      "The trials of an experiment directory as a pandas DataFrame indexed by trial (the "
      "store's columns and both objectives, without the details).");
}

}  // namespace swimbench::python
