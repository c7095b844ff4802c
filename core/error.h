// Errors raised at the edges (files, command line, model text). Each names where the bad input came from
// (a file or a flag), which field is wrong, and what was expected, so the CLI can print one line and exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace rummage {

class InputError : public std::runtime_error {
 public:
  // source: a file path or a command-line flag; field: a JSON path such as "types[3].size" (may be empty).
  InputError(std::string source, std::string field, const std::string& problem);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }  // what() without the source and field

 private:
  std::string source_;
  std::string field_;
  std::string problem_;
};

}  // namespace rummage
