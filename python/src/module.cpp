// The Python module `swimbench`: the geometric model, its co-optimisation and the trial store,
// called from Python with the command line's behaviour and errors (docs/python.md).
#include <pybind11/pybind11.h>

#include <string>

#include "module_parts.hpp"
#include "swimbench/bench/trial/trial_store.hpp"
#include "swimbench/optimizer/evaluation.hpp"
#include "swimbench/optimizer/gait_file.hpp"

namespace py = pybind11;

PYBIND11_MODULE(swimbench, m) {
  m.doc() = "swimbench: gait files, evaluation, gradients, co-optimisation, experiments";
  m.attr("__version__") = SWIMBENCH_VERSION;
  // Bad input is a ValueError naming the field, as the command line names it (exit status 2
  // there); a missing gait file is a FileNotFoundError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const swimbench::optimizer::GaitFileError& e) {
      PyErr_SetString(e.expected() == "no such file" ? PyExc_FileNotFoundError : PyExc_ValueError,
                      e.what());
    } catch (const swimbench::optimizer::EvaluationRefused& e) {
      PyErr_SetString(PyExc_ValueError, (std::string("refused: ") + e.what()).c_str());
    } catch (const swimbench::bench::TrialStoreError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  swimbench::python::add_gait_functions(m);
  swimbench::python::add_optimize_function(m);
  swimbench::python::add_experiment_functions(m);
}
