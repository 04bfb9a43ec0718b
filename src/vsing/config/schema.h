// The options' schemas (vsing/core/schema.h declares the mechanism): check_bounds, the Markdown key tables and
// the generated blocks of a document. The YAML reader is schema_yaml.h, the JSON writer and reader schema_json.h.
#pragma once

#include <string>
#include <vector>

#include "vsing/core/schema.h"
#include "vsing/io/input_error.h"

namespace vsing::config {

namespace detail {

/// check(): every number and integer within its bounds (sections whose presence flag is off are skipped).
struct Checker {
  std::string prefix;
  template <class D>
  void number(const char* key, D& x, Bounds b, const char*, const char*) {
    if constexpr (std::is_same_v<Bare<D>, std::optional<double>>) {
      if (x && !b.contains(*x)) throw InputError("", 0, join_path(prefix, key), bounds_message(b, *x, false));
    } else {
      if (!b.contains(x)) throw InputError("", 0, join_path(prefix, key), bounds_message(b, x, false));
    }
  }
  template <class I>
  void integer(const char* key, I& x, Bounds b, const char*, const char*) {
    if (!b.contains(static_cast<double>(x)))
      throw InputError("", 0, join_path(prefix, key), bounds_message(b, static_cast<double>(x), true));
  }
  template <class B> void flag(const char*, B&, const char*) {}
  template <class E, class C> void choice(const char*, E&, const C&, const char*) {}
  template <class S> void text(const char*, S&, const char*) {}
  template <class Sub>
  void section(const char* key, Sub& x, const char*, const bool* presence = nullptr) {
    if (presence && !*presence) return;
    Checker inner{join_path(prefix, key)};
    Bare<Sub>::schema(x, inner);
  }
  void custom(const char*, const char*, const char*) {}
};

}  // namespace detail

/// Throws InputError("", 0, dotted key, "expected a number >= 0, found -1") for the first number or integer of
/// `o` outside its bounds. (YamlSection::check moves such an error to a scenario's file and line.)
template <class T>
void check_bounds(const T& o) {
  detail::Checker v{""};
  T::schema(o, v);
}

/// The key table of T as Markdown: key (dotted under `prefix`), type, default, allowed values, unit, meaning.
/// Sections appear as their own rows ("mapping"); `prefix` ("servo.experiments[].controller") heads the keys.
std::string markdown_table(const std::vector<FieldInfo>& fields, const std::string& prefix = "");

/// A generated key table of a document: the text between "<!-- schema: NAME -->" and "<!-- /schema -->".
struct SchemaTable {
  std::string name;    ///< e.g. "servo.controller"
  std::string prefix;  ///< the keys' prefix in a scenario, e.g. "servo.experiments[].controller"
  std::vector<FieldInfo> fields;
};
struct SchemaBlocks {
  std::string text;                ///< the document with every block regenerated
  std::vector<std::string> stale;  ///< blocks whose text differed from their table
  std::vector<std::string> missing;  ///< tables with no block in the document
};
/// Regenerates the blocks of `document` from `tables`. Throws vsing::Error (naming the line) for a block with
/// no end marker or a name that is not a table.
SchemaBlocks update_schema_blocks(const std::string& document, const std::vector<SchemaTable>& tables);

}  // namespace vsing::config
