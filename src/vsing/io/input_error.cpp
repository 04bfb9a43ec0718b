// Input errors with their location.
#include "vsing/io/input_error.h"

namespace vsing {

namespace {
std::string format(const std::string& file, int line, const std::string& field, const std::string& message) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!field.empty()) s += "'" + field + "': ";
  return s + message;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string message)
    : Error(format(file, line, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)),
      line_(line) {}

}  // namespace vsing
