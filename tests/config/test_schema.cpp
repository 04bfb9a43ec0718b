// The schema's checker and documents (vsing/config/schema.h) and its field list (vsing/core/schema.h) on the
// example struct of tests/support/schema_example.h, which has every kind of field: what each visitor makes of
// one declaration. Expected values are the declaration's own defaults and bounds, written out by hand.
#include "vsing/config/schema.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/schema_example.h"

namespace vsing::config {
namespace {

using namespace vsing::config::test;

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
