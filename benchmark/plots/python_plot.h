// Runs an embedded matplotlib script (scripts travel inside the binary) with python3.
#pragma once

#include <string>
#include <vector>

namespace rummage {

// Feeds script to `python3 - args...` on stdin. Throws InputError("python3", name, ...) when python3 or
// matplotlib is missing or the script fails, so the caller can report a one-line error.
void RunPythonScript(const std::string& name, const std::string& script, const std::vector<std::string>& args);

}  // namespace rummage
