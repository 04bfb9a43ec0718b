// Memory estimates checked against the machine (or $VSING_MEMORY_LIMIT) before the allocation.
#include "vsing/io/memory_budget.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "vsing/io/input_error.h"

namespace vsing {

std::string human_bytes(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000 && u < 6) b /= 1000, ++u;
  char s[64];
  std::snprintf(s, sizeof s, u ? "%.1f %s" : "%.0f %s", b, units[u]);
  return s;
}

double memory_limit() {
  double limit = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (const char* e = std::getenv("VSING_MEMORY_LIMIT")) {
    char* end = nullptr;
    double v = std::strtod(e, &end);
    const std::string suffix = end ? std::string(end) : std::string();
    if (end == e) v = -1;  // no number at all ("", "G")
    else if (suffix == "K" || suffix == "k") v *= 1e3;
    else if (suffix == "M" || suffix == "m") v *= 1e6;
    else if (suffix == "G" || suffix == "g") v *= 1e9;
    else if (suffix == "T" || suffix == "t") v *= 1e12;
    else if (!suffix.empty()) v = -1;
    if (!(v > 0) || !(v < 1e30))
      throw InputError("environment", 0, "VSING_MEMORY_LIMIT", std::string("found '") + e + "', expected a size such as 2G, 500M or 1000000");
    limit = limit > 0 ? std::min(limit, v) : v;
  }
  return limit;
}

void check_memory(const std::string& where, const std::string& field, double bytes, const std::string& what,
                  const std::string& expected) {
  const double limit = memory_limit();
  if (limit > 0 && !(bytes <= limit))  // NaN (an overflowed estimate) is refused too
    throw InputError(where, 0, field,
                     "needs about " + human_bytes(bytes) + " of memory (" + what + ") but " + human_bytes(limit) +
                         " are available, expected " + expected);
}

}  // namespace vsing
