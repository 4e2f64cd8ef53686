#pragma once
// Python objects to JSON and back, so that the module reads a gait handed to it as a dict with
// the same reader (and the same field-naming errors) as a gait file, and returns what the
// command line prints as JSON as Python objects.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace swimbench::python {

// dict, list, tuple, str, bool, int, float, None, and anything with tolist() (NumPy arrays and
// scalars). Throws pybind11::value_error naming `where` for anything else, a non-string key or
// a nesting deeper than 64.
nlohmann::json to_json(pybind11::handle object, const std::string& where);
pybind11::object from_json(const nlohmann::json& value);

}  // namespace swimbench::python
