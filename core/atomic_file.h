// Writing result files so that a crash or a kill never leaves a half-written file behind.
#pragma once

#include <string>

namespace rummage {

// Writes contents to a temporary file beside path, flushes it to disk, then renames it over path.
// Throws InputError naming path if the directory is missing or not writable.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace rummage
