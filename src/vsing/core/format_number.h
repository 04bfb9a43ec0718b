// A number as messages print it: the shortest text that reads back as the same double ("-15", "0.1",
// "1e+300", "nan"), never std::to_string's fixed six decimals ("-15.000000", 309 digits for 1e300).
#pragma once

#include <string>

namespace vsing {

/// The shortest decimal text that parses back to exactly `v` (std::to_chars' shortest round trip), "nan",
/// "inf" or "-inf". For error messages and labels; the CSV writers keep their own fixed format.
std::string format_number(double v);

}  // namespace vsing
