#include "py_json.hpp"

#include <pybind11/stl.h>

namespace swimbench::python {

namespace py = pybind11;
using nlohmann::json;

namespace {
constexpr int kMaxDepth = 64;  // a gait is 3 deep; a list that holds itself must end somewhere

json convert(py::handle o, const std::string& where, int depth) {
  if (depth > kMaxDepth) throw py::value_error(where + ": nested deeper than 64 levels");
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) {
    try {
      return o.cast<long long>();
    } catch (const py::cast_error&) {
      throw py::value_error(where + ": an integer too large for a 64-bit number");
    }
  }
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    json out = json::object();
    for (const auto& [k, v] : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::value_error(where + ": a key that is not a string");
      const std::string key = k.cast<std::string>();
      out[key] = convert(v, where + "." + key, depth + 1);
    }
    return out;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    json out = json::array();
    std::size_t i = 0;
    for (const auto& v : o)
      out.push_back(convert(v, where + "[" + std::to_string(i++) + "]", depth + 1));
    return out;
  }
  if (py::hasattr(o, "tolist")) return convert(o.attr("tolist")(), where, depth + 1);
  throw py::value_error(where + ": cannot be read as a number, text, list or dict (a " +
                        std::string(py::str(o.get_type().attr("__name__"))) + ")");
}
}  // namespace

json to_json(py::handle object, const std::string& where) {
  return convert(object, where, 0);
}

py::object from_json(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case json::value_t::number_integer:
      return py::int_(v.get<long long>());
    case json::value_t::number_unsigned:
      return py::int_(v.get<unsigned long long>());
    case json::value_t::number_float:
      return py::float_(v.get<double>());
    case json::value_t::string:
      return py::str(v.get<std::string>());
    case json::value_t::array: {
      py::list out;
      for (const auto& e : v) out.append(from_json(e));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [k, e] : v.items()) out[py::str(k)] = from_json(e);
      return out;
    }
    default:
      return py::none();
  }
}

}  // namespace swimbench::python
