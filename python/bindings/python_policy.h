// A Python class (a rummage.Policy subclass) as a registered policy, for the extension (rummage.register_policy)
// and for the rummage program (--python-policy, cli/python_policies.cc) alike.
//
// The GIL: a Python policy's factory and calls take the GIL for their duration and give it back, so trials of C++
// policies on other threads run on without it (whoever runs the suite releases the GIL for the run). A Python
// exception becomes a std::runtime_error "Type: message", made with the GIL held, so RunEpisode records its text
// and ends the trial as policy_failure.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "planners/policy_registry.h"

namespace rummage::python {

// params: rummage.Param objects (name, type "int"/"float"/"bool", default, min, max, doc). The class is kept for
// the life of the process. Throws InputError for a taken name, ValueError for a bad parameter type or
// posterior_samples outside [10, 100000].
void RegisterPythonPolicy(PolicyRegistry& registry, pybind11::object cls, const std::string& name,
                          const std::string& description, const pybind11::list& params, int posterior_samples);

}  // namespace rummage::python
