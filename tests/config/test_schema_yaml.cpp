// The schema's YAML reader (vsing/config/schema_yaml.h) on the example struct of tests/support/schema_example.h:
// what it reads, what it keeps, and its file:line:field errors (expected texts written out by hand).
#include "vsing/config/schema_yaml.h"

#include <gtest/gtest.h>

#include "support/schema_example.h"

namespace vsing::config {
namespace {

using namespace vsing::config::test;

TEST(SchemaYaml, YamlReaderReadsGivenKeysAndKeepsTheOthers) {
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

TEST(SchemaYaml, YamlReaderErrorsNameFileLineAndKey) {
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

}  // namespace
}  // namespace vsing::config
