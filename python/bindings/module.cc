// _rummage: the C++ side of the Python package `rummage` (python/rummage/__init__.py re-exports it).
#include <pybind11/pybind11.h>

#include "core/error.h"
#include "core/version.h"
#include "python/bindings/bindings.h"

PYBIND11_MODULE(_rummage, m) {
  m.doc() = "Rummage: manipulation-based search for occluded objects (C++ core)";
  m.attr("__version__") = RUMMAGE_VERSION;
  // Bad input (files, fields, ids, parameters) raises rummage.InputError, a ValueError naming the file and field.
  pybind11::register_exception<rummage::InputError>(m, "InputError", PyExc_ValueError);
  rummage::python::BindRegistries(m);
  rummage::python::BindContext(m);
  rummage::python::BindEnv(m);
  rummage::python::BindVectorEnv(m);
  rummage::python::BindPolicies(m);
  rummage::python::BindBench(m);
}
