// The shortest round-trip text of a double, for messages.
#include "vsing/core/format_number.h"

#include <charconv>
#include <cmath>

namespace vsing {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip (C++17)
  return std::string(buf, r.ptr);
}

}  // namespace vsing
