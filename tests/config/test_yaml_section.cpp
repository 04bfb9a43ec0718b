// Tests of vsing/config/yaml_section: typed getters with dotted paths and lines in errors, unknown keys.
#include "vsing/config/yaml_section.h"

#include <gtest/gtest.h>

using namespace vsing;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(YamlSection, GettersAndDefaults) {
  const YamlSection s = YamlSection::parse("a: 1.5\nb: [1, 2, 3]\nc: {d: true, e: text}\nn: 4\n", "s.yaml");
  EXPECT_DOUBLE_EQ(s.number("a"), 1.5);
  EXPECT_DOUBLE_EQ(s.number("zz", 7.0), 7.0);
  EXPECT_EQ(s.vec3("b"), Vec3(1, 2, 3));
  EXPECT_TRUE(s.child("c").boolean("d", false));
  EXPECT_EQ(s.child("c").string("e"), "text");
  EXPECT_EQ(s.integer("n"), 4);
  EXPECT_EQ(s.child("c").path(), "c");
}

TEST(YamlSection, ErrorsCarryFileLineAndPath) {
  const YamlSection s = YamlSection::parse("a: x\nlist:\n  - {r: -1}\n  - {r: 2, extra: 3}\n", "s.yaml");
  EXPECT_EQ(error_of([&] { s.number("a"); }), "s.yaml:1: 'a': expected a number, found 'x'");
  const auto items = s.child("list").items();
  EXPECT_EQ(error_of([&] { items[0].positive("r", 1.0); }), "s.yaml:3: 'list[0].r': expected a number > 0, found -1");
  EXPECT_EQ(error_of([&] { items[1].allow_only({"r"}); }), "s.yaml:4: 'list[1].extra': unknown field (allowed here: r)");
  EXPECT_EQ(error_of([&] { s.child("missing"); }), "s.yaml:1: 'missing': missing field");
  EXPECT_NE(error_of([] { YamlSection::parse("a: [1, 2\n", "bad.yaml"); }).find("bad.yaml:"), std::string::npos);
  EXPECT_NE(error_of([&] { s.vec3("a"); }).find("expected a list of 3 numbers"), std::string::npos);
}

// What yaml-cpp's node API would let through silently, refused with the line and the key.
TEST(YamlSection, DuplicateKeysSecondDocumentsAliasesAndDeepNestingAreRefused) {
  auto err = [](const std::string& text) { return error_of([&] { YamlSection::parse(text, "s.yaml"); }); };
  EXPECT_EQ(err("a: 1\nb:\n  c: 2\n  c: 3\n"), "s.yaml:4: 'b.c': duplicate key, expected each key once in a mapping");
  EXPECT_EQ(err("a: 1\na: 2\n"), "s.yaml:2: 'a': duplicate key, expected each key once in a mapping");
  EXPECT_EQ(err("a: 1\n---\nb: 2\n"), "s.yaml:2: a second YAML document ('---'), expected a single document");
  EXPECT_EQ(err("---\na: 1\n---\nb: 2\n"), "s.yaml:3: a second YAML document ('---'), expected a single document");
  EXPECT_EQ(err("a: &x [1, 2]\nb: *x\n"),
            "s.yaml:2: YAML aliases (*name) are not supported in a scenario, expected the values written out");
  EXPECT_NE(err(std::string(200, '[') + std::string(200, ']')).find("nesting deeper than 64 levels"), std::string::npos);
  EXPECT_NE(err(std::string("a: 1\0b: 2\n", 10)).find("NUL byte"), std::string::npos);
  EXPECT_NE(err("a: [1, 2\n").find("YAML syntax error"), std::string::npos);
  // The same key in two different mappings, one document with its markers: fine.
  EXPECT_EQ(err("---\na: {k: 1}\nb: {k: 2}\n...\n"), "");
}
