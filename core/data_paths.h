// Where Rummage's shipped data lives (the catalog and object assets, the robot, the training containers under
// models/, the suites under benchmark/suites/), and how a file's relative paths find it. One root holds both
// folders, as in the source tree: the installed share folder (<prefix>/share/rummage) for an installed rummage, the
// source tree for one run from its build tree; RUMMAGE_DATA_DIR overrides both.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rummage {

// The data root, or none when neither is there (a moved build tree).
std::optional<std::string> DataRoot();

// A path that `file` (a suite) names relative to itself: beside the file if it exists there; else, for a copied
// suite whose ../../models/... points nowhere, the same relative path from the shipped suites' folder
// (DataRoot()/benchmark/suites). An absolute path is returned as it is. When neither exists, the path beside the
// file (for the caller's error).
std::string ResolveBesideOrShipped(const std::string& relative, const std::string& file);

// The shipped suites' names ("paper-fig4", ...), sorted.
std::vector<std::string> ShippedSuiteNames();

// A shipped suite with its task id (its "id" field, core/task_id.h).
struct ShippedTask {
  std::string id;    // "rummage/paper-fig4-v1"
  std::string path;  // the suite file
};
// Every shipped suite that names an id, by id.
std::vector<ShippedTask> ShippedTasks();

// The suite a command names: an existing file as it is, a shipped suite by name ("paper-fig4", or
// "paper-fig4.json"), or a shipped suite by task id ("rummage/paper-fig4-v1"). Throws InputError(source, "", ...)
// for anything else: an id of a version not shipped names the current version; an unknown id, the closest ids;
// any other name, the shipped names.
std::string FindSuite(const std::string& name_or_path, const std::string& source);

}  // namespace rummage
