// Field-named checks of the servo's options.
#include "vsing/servo/options_check.h"

#include <cmath>

#include "vsing/core/format_number.h"
#include "vsing/core/types.h"

namespace vsing::servo {

void require_nonneg(double x, const std::string& what) {
  if (!(x >= 0) || !std::isfinite(x)) throw Error(what + " must be a finite number >= 0, found " + format_number(x));
}
void require_pos(double x, const std::string& what) {
  if (!(x > 0) || !std::isfinite(x)) throw Error(what + " must be a finite number > 0, found " + format_number(x));
}

}  // namespace vsing::servo
