// The schema mechanism (vsing/config/schema.h, schema_yaml.h, schema_json.h) on a struct declared here with
// every kind of field: what each visitor makes of one declaration. Expected values are the declaration's own
// defaults and bounds, written out by hand below.
#include "vsing/config/schema.h"

#include <gtest/gtest.h>

#include "vsing/config/schema_json.h"
#include "vsing/config/schema_yaml.h"

namespace vsing::config {
namespace {

enum class Colour { Red, Green };
std::string colour_name(Colour c) { return c == Colour::Red ? "red" : "green"; }
Colour parse_colour(const std::string& s) {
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

TEST(Schema, FieldsListEveryKeyWithItsDefaultAndBounds) {
  const auto f = fields_of<Outer>();
  std::vector<std::string> paths;
  for (const auto& x : f) paths.push_back(x.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"weight", "limit", "count", "loud", "colour", "label", "inner", "inner.gain",
                                             "always", "always.gain", "goal"}));
  EXPECT_EQ(f[0].default_text, "1");
  EXPECT_EQ(f[0].allowed, ">= 0");
  EXPECT_EQ(f[1].default_text, "none");
  EXPECT_TRUE(f[1].optional);
  EXPECT_EQ(f[1].allowed, "> 0");
  EXPECT_EQ(f[2].allowed, "in [1, 10]");
  EXPECT_EQ(f[3].default_text, "false");
  EXPECT_EQ(f[4].allowed, "red, green");
  EXPECT_EQ(f[4].default_text, "red");
  EXPECT_EQ(f[7].unit, "1/s");
  EXPECT_EQ(f[10].kind, FieldKind::Custom);
  EXPECT_EQ(keys_of<Outer>(), (std::vector<std::string>{"weight", "limit", "count", "loud", "colour", "label", "inner", "always", "goal"}));
  ASSERT_TRUE(find_field<Outer>("inner.gain"));
  EXPECT_FALSE(find_field<Outer>("inner.weight"));
}

TEST(Schema, CanonicalChoiceThroughTheParser) {
  EXPECT_EQ(canonical_choice<Outer>("colour", "rouge"), std::optional<std::string>("red"));
  EXPECT_EQ(canonical_choice<Outer>("colour", "green"), std::optional<std::string>("green"));
  EXPECT_FALSE(canonical_choice<Outer>("colour", "blue"));
  EXPECT_FALSE(canonical_choice<Outer>("weight", "red"));
}

TEST(Schema, BoundsTextsAndMessages) {
  EXPECT_EQ(at_least(0).text(), ">= 0");
  EXPECT_EQ(greater_than(0).text(), "> 0");
  EXPECT_EQ(in_range(1, 100000).text(), "in [1, 100000]");
  EXPECT_EQ(from_below(0, 90).text(), "in [0, 90)");
  EXPECT_EQ(above_up_to(0, 1).text(), "in (0, 1]");
  EXPECT_EQ(any_number().text(), "");
  EXPECT_EQ(bounds_message(at_least(0), -1, false), "expected a number >= 0, found -1");
  EXPECT_EQ(bounds_message(in_range(1, 10), 0, true), "expected an integer in [1, 10], found 0");
  EXPECT_FALSE(at_least(0).contains(std::nan("")));
  EXPECT_FALSE(any_number().contains(HUGE_VAL));
}

TEST(Schema, YamlReaderReadsGivenKeysAndKeepsTheOthers) {
  const auto s = YamlSection::parse("weight: 2.5\nlimit: 0.3\ncolour: rouge\ninner: {gain: 4}\nlabel: y\ngoal: desired\n", "t.yaml");
  Outer o;
  read_yaml(s, o);
  EXPECT_EQ(o.weight, 2.5);
  ASSERT_TRUE(o.limit);
  EXPECT_EQ(*o.limit, 0.3);
  EXPECT_EQ(o.count, 3);
  EXPECT_EQ(o.colour, Colour::Red);  // the old spelling 'rouge' through the parser
  EXPECT_TRUE(o.inner.enabled);      // presence
  EXPECT_EQ(o.inner.gain, 4.0);
  EXPECT_FALSE(o.always.enabled);
  EXPECT_EQ(o.label, "y");
}

InputError read_error(const std::string& text) {
  Outer o;
  try {
    read_yaml(YamlSection::parse(text, "t.yaml"), o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", 0, "", "");
}

TEST(Schema, YamlReaderErrorsNameFileLineAndKey) {
  auto e = read_error("weight: 1\ncount: 11\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "count");
  EXPECT_EQ(e.message(), "expected an integer in [1, 10], found 11");
  e = read_error("weight: 1\ninner:\n  gain: 0\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "inner.gain");
  EXPECT_EQ(e.message(), "expected a number > 0, found 0");
  e = read_error("colour: blue\n");
  EXPECT_EQ(e.field(), "colour");
  EXPECT_EQ(e.message(), "unknown colour 'blue': expected red or green");
  e = read_error("wieght: 1\n");
  EXPECT_EQ(e.field(), "wieght");
  EXPECT_EQ(e.message(), "unknown field (allowed here: weight, limit, count, loud, colour, label, inner, always, goal)");
  e = read_error("loud: maybe\n");
  EXPECT_EQ(e.message(), "expected true or false, found 'maybe'");
}

TEST(Schema, CheckBoundsNamesTheDottedKey) {
  Outer o;
  EXPECT_NO_THROW(check_bounds(o));
  o.inner.gain = -1;
  EXPECT_NO_THROW(check_bounds(o));  // a section that is not enabled is not checked
  o.inner.enabled = true;
  try {
    check_bounds(o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "inner.gain");
    EXPECT_EQ(e.message(), "expected a number > 0, found -1");
  }
  o = Outer{};
  o.limit = 0.0;
  EXPECT_THROW(check_bounds(o), InputError);
  o = Outer{};
  o.weight = std::nan("");
  EXPECT_THROW(check_bounds(o), InputError);
}

TEST(Schema, JsonWriterWritesWhatIsSet) {
  Outer o;
  auto j = to_json(o);
  EXPECT_EQ(j["weight"], 1.0);
  EXPECT_FALSE(j.contains("limit"));
  EXPECT_FALSE(j.contains("inner"));
  EXPECT_EQ(j["always"]["gain"], 2.0);
  EXPECT_EQ(j["colour"], "red");
  EXPECT_FALSE(j.contains("goal"));
  o.limit = 0.5;
  o.inner.enabled = true;
  o.colour = Colour::Green;
  j = to_json(o);
  EXPECT_EQ(j["limit"], 0.5);
  EXPECT_EQ(j["inner"]["gain"], 2.0);
  EXPECT_EQ(j["colour"], "green");
}

TEST(Schema, JsonReaderReadsBackWhatTheWriterWrote) {
  Outer o;
  o.weight = 0.25, o.limit = 7.0, o.count = 9, o.loud = true, o.colour = Colour::Green, o.label = "z";
  o.inner.enabled = true, o.inner.gain = 0.5, o.always.gain = 3.0;
  Outer back;
  from_json(to_json(o), back);
  EXPECT_EQ(to_json(back), to_json(o));
  EXPECT_TRUE(back.inner.enabled);
  nlohmann::json bad = to_json(o);
  bad["inner"]["gain"] = -2.0;
  try {
    from_json(bad, back);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "inner.gain");
    EXPECT_EQ(e.message(), "expected a number > 0, found -2");
  }
  bad = to_json(o);
  bad["count"] = 2.5;
  EXPECT_THROW(from_json(bad, back), InputError);
  bad["count"] = "two";
  EXPECT_THROW(from_json(bad, back), InputError);
}

TEST(Schema, MarkdownTableHasOneRowPerFieldAndEscapesPipes) {
  const std::string t = markdown_table(fields_of<Outer>(), "top");
  EXPECT_NE(t.find("| `top.inner.gain` | number | `2` | > 0 | 1/s | how fast |"), std::string::npos) << t;
  EXPECT_NE(t.find("which \\| one"), std::string::npos);
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 2 + 11);
}

TEST(Schema, DocumentBlocksAreRegeneratedAndStaleOnesNamed) {
  const std::vector<SchemaTable> tables = {{"outer", "top", fields_of<Outer>()}, {"inner", "", fields_of<Inner>()}};
  const std::string doc = "# Keys\n\n<!-- schema: outer -->\nold table\n<!-- /schema -->\n\nprose\n";
  const SchemaBlocks b = update_schema_blocks(doc, tables);
  EXPECT_EQ(b.stale, std::vector<std::string>{"outer"});
  EXPECT_EQ(b.missing, std::vector<std::string>{"inner"});
  EXPECT_EQ(b.text, "# Keys\n\n<!-- schema: outer -->\n" + markdown_table(tables[0].fields, "top") + "<!-- /schema -->\n\nprose\n");
  const SchemaBlocks again = update_schema_blocks(b.text, tables);  // a regenerated document is up to date
  EXPECT_TRUE(again.stale.empty());
  EXPECT_EQ(again.text, b.text);
  EXPECT_THROW(update_schema_blocks("<!-- schema: outer -->\nno end\n", tables), Error);
  EXPECT_THROW(update_schema_blocks("<!-- schema: nope -->\n<!-- /schema -->\n", tables), Error);
}

}  // namespace
}  // namespace vsing::config
