// The schema's texts: bounds as messages say them.
#include "vsing/core/schema.h"

#include <cmath>

namespace vsing::config {

namespace {
// A bound as a scenario writes it: integers in full ("100000", not format_number's shortest "1e+05").
std::string bound_text(double x) {
  if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return format_number(x);
}
}  // namespace

std::string Bounds::text() const {
  const bool below = bounded_below(), above = bounded_above();
  if (below && above)
    return std::string("in ") + (lo_open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) + (hi_open ? ")" : "]");
  if (below) return std::string(lo_open ? "> " : ">= ") + bound_text(lo);
  if (above) return std::string(hi_open ? "< " : "<= ") + bound_text(hi);
  return "";
}

std::string bounds_message(const Bounds& b, double found, bool integer) {
  const std::string what = integer ? "an integer" : "a number";
  const std::string range = b.text();
  // An integer as written (3000000000, not 3e+09).
  return "expected " + (range.empty() ? "a finite number" : what + " " + range) + ", found " +
         (integer ? bound_text(found) : format_number(found));
}

}  // namespace vsing::config
