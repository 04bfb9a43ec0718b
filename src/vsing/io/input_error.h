// Errors in user input that name the file, the line, the field and what was expected.
#pragma once

#include <string>

#include "vsing/core/types.h"

namespace vsing {

/// Bad user input. what() reads "FILE:LINE: 'FIELD': MESSAGE" (no file: "<input>"; line <= 0, no field: omitted).
class InputError : public Error {
 public:
  InputError(std::string file, int line, std::string field, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, field_, message_;
  int line_;
};

}  // namespace vsing
