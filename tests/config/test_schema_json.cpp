// The schema's JSON writer and reader (vsing/config/schema_json.h) on the example struct of
// tests/support/schema_example.h: what is written, what is left out, and reading back (expected values by hand).
#include "vsing/config/schema_json.h"

#include <gtest/gtest.h>

#include "support/schema_example.h"

namespace vsing::config {
namespace {

using namespace vsing::config::test;

TEST(SchemaJson, JsonWriterWritesWhatIsSet) {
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

TEST(SchemaJson, JsonReaderReadsBackWhatTheWriterWrote) {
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

}  // namespace
}  // namespace vsing::config
