// Checks shared by the servo's option structs: a finite number ≥ 0 or > 0, named by its field.
#pragma once

#include <string>

namespace vsing::servo {

/// Throws vsing::Error "<field> must be a finite number >= 0, found <x>".
void require_nonneg(double x, const std::string& field);
/// Throws vsing::Error "<field> must be a finite number > 0, found <x>".
void require_pos(double x, const std::string& field);

}  // namespace vsing::servo
