#pragma once
// The parts of the Python module `swimbench`, each adding its functions; and the conversions
// they share (a gait handed over as a path or a dict, NumPy arrays out).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::python {

void add_gait_functions(pybind11::module_& m);        // gait files, evaluate, gradient, field
void add_optimize_function(pybind11::module_& m);     // the co-optimisation
void add_experiment_functions(pybind11::module_& m);  // reading an experiment directory

// A gait file's path (str or os.PathLike), or the file's object as a dict (NumPy arrays allowed
// for the numbers), read by the same reader as the command line's.
optimizer::GaitFile gait_of(pybind11::handle gait);
// The gait file as a dict, its control points as a (modes x points) array.
pybind11::dict gait_dict(const optimizer::GaitFile& file);

// ValueError "NAME: expected a value in [LO, HI], got V" when out of range.
void check_range(const char* name, double value, double lo, double hi);

pybind11::array_t<double> to_array(const Eigen::VectorXd& v);
pybind11::array_t<double> to_array(const Eigen::MatrixXd& m);

}  // namespace swimbench::python
