// A results struct written as a CSV row by its schema (vsing/config/schema_csv.h): the header is its keys in
// order, each value as its kind is written (expected rows written out by hand below).
#include "vsing/config/schema_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace vsing::config {
namespace {

enum class Side { Left, Right };
std::string side_name(Side s) { return s == Side::Left ? "left" : "right"; }
Side parse_side(const std::string& s) {
  if (s == "left") return Side::Left;
  if (s == "right") return Side::Right;
  throw Error("unknown side '" + s + "'");
}

struct Row {
  long id = 0;
  double x = 0;
  bool ok = false;
  Side side = Side::Left;
  std::string note;
  template <class Self, class V>
  static void schema(Self& o, V& v) {
    v.integer("id", o.id, at_least(0), "", "the row");
    v.custom("name", "text", "derived");
    v.number("x", o.x, any_number(), "m", "a number");
    v.flag("ok", o.ok, "a flag");
    v.choice("side", o.side, choices({Side::Left, Side::Right}, &side_name, &parse_side), "a choice");
    v.text("note", o.note, "a text");
    v.custom("twice", "integer", "derived");
  }
};

std::string row_text(const Row& r) {
  std::ostringstream os;
  write_csv_row(os, r, [&](const std::string& key) -> std::variant<std::string, long long> {
    if (key == "name") return "row" + std::to_string(r.id);
    return 2 * r.id;
  });
  return os.str();
}

TEST(SchemaCsv, TheHeaderIsTheKeysInOrder) {
  EXPECT_EQ(csv_header<Row>(), "id,name,x,ok,side,note,twice");
}

TEST(SchemaCsv, EachKindIsWrittenAsItsColumnReadsIt) {
  Row r;
  r.id = 7, r.x = 0.1, r.ok = true, r.side = Side::Right, r.note = "n";
  // 0.1 with 17 significant digits (format_double), true as 1, the choice by its name.
  EXPECT_EQ(row_text(r), "7,row7,0.10000000000000001,1,right,n,14");
  r.x = std::nan(""), r.ok = false, r.side = Side::Left, r.note.clear();
  EXPECT_EQ(row_text(r), "7,row7,nan,0,left,,14");
  r.x = -INFINITY;
  EXPECT_EQ(row_text(r), "7,row7,-inf,0,left,,14");
}

}  // namespace
}  // namespace vsing::config
