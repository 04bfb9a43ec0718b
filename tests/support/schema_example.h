// An options struct with every kind of schema field (vsing/core/schema.h), for the tests of the schema's
// visitors (tests/config/test_schema*.cpp): its defaults and bounds are the expected values those tests write
// out by hand.
#pragma once

#include <optional>
#include <string>

#include "vsing/core/schema.h"

namespace vsing::config::test {

enum class Colour { Red, Green };
inline std::string colour_name(Colour c) { return c == Colour::Red ? "red" : "green"; }
inline Colour parse_colour(const std::string& s) {
  if (s == "red" || s == "rouge") return Colour::Red;
  if (s == "green") return Colour::Green;
  throw Error("unknown colour '" + s + "': expected red or green");
}

struct Inner {
  bool enabled = false;
  double gain = 2.0;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("gain", o.gain, greater_than(0), "1/s", "how fast");
  }
};

struct Outer {
  double weight = 1.0;
  std::optional<double> limit;
  long count = 3;
  bool loud = false;
  Colour colour = Colour::Red;
  std::string label = "x";
  Inner inner;
  Inner always;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.number("weight", o.weight, at_least(0), "", "a weight");
    v.number("limit", o.limit, greater_than(0), "m/s", "a bound (absent: none)");
    v.integer("count", o.count, in_range(1, 10), "", "how many");
    v.flag("loud", o.loud, "say it");
    v.choice("colour", o.colour, choices({Colour::Red, Colour::Green}, &colour_name, &parse_colour), "which | one");
    v.text("label", o.label, "a name");
    v.section("inner", o.inner, "enabled when given", &o.inner.enabled);
    v.section("always", o.always, "always there");
    v.custom("goal", "point or 'desired'", "read by hand");
  }
};

}  // namespace vsing::config::test
