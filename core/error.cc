#include "core/error.h"

namespace rummage {
namespace {

std::string FormatInputError(const std::string& source, const std::string& field, const std::string& problem) {
  std::string message = source.empty() ? std::string("<input>") : source;
  if (!field.empty()) message += ": " + field;
  message += ": " + problem;
  // One line, always: the CLI prints this verbatim.
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

}  // namespace

InputError::InputError(std::string source, std::string field, const std::string& problem)
    : std::runtime_error(FormatInputError(source, field, problem)),
      source_(std::move(source)),
      field_(std::move(field)),
      problem_(problem) {}

}  // namespace rummage
