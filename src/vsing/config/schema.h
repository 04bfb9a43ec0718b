// One declaration per option. An options struct lists its fields once, next to its members:
//
//   struct VisualOptions {
//     double weight = 1.0, gain = 1.0;
//     InteractionAt interaction = InteractionAt::Current;
//     template <class Self, class V> static void schema(Self& o, V& v) {
//       v.number("weight", o.weight, config::at_least(0), "", "w_vs, the visual task's weight in eq. (19)");
//       ...
//     }
//   };
//
// and every reader, checker, writer and document of those options is a visitor of that list: the YAML reader
// with its file:line:field errors (schema_yaml.h), the JSON writer (schema_json.h), check() below, the list of
// fields with their dotted keys, defaults, bounds and docs (fields_of: docs/scenario.md's key tables, a grid's
// legal axes, the CLI's and Python's defaults). Defaults are the struct's member initializers, read off a
// default-constructed instance: they too are written once.
//
// A visitor V has these members (Self is T or const T, so one list serves readers and writers):
//   number(key, double& | std::optional<double>&, Bounds, unit, doc)   a finite number (optional: absent = none)
//   integer(key, I&, Bounds, unit, doc)                                  an integer (int, long, std::uint64_t)
//   flag(key, bool&, doc)                                                true / false
//   choice(key, E&, const Choices<E>&, doc)                              one of named values (an enum)
//   text(key, std::string&, doc)                                         free text
//   section(key, Sub&, doc[, bool* presence])                            a nested mapping with its own schema();
//                                                                        presence (optional) is set when the
//                                                                        section is given, and a writer skips
//                                                                        the section while it is false
//   custom(key, type, doc)                                               a key read by hand code (a pose, a point
//                                                                        or 'desired', a list of task names):
//                                                                        declared here for the allowed keys and
//                                                                        the docs only
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "vsing/core/format_number.h"
#include "vsing/io/input_error.h"

namespace vsing::config {

/// The allowed interval of a number or integer field; numbers are also always finite.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  bool bounded_below() const { return std::isfinite(lo); }
  bool bounded_above() const { return std::isfinite(hi); }
  /// ">= 0", "> 0", "<= 1", "in [1, 100000]", "in (0, 90)", or "" when unbounded.
  std::string text() const;
};
inline Bounds any_number() { return {}; }
inline Bounds at_least(double lo) { return Bounds{lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Bounds greater_than(double lo) { return Bounds{lo, std::numeric_limits<double>::infinity(), true, false}; }
inline Bounds in_range(double lo, double hi) { return Bounds{lo, hi, false, false}; }
/// (lo, hi]: e.g. a σ that must be > 0 and at most a limit.
inline Bounds above_up_to(double lo, double hi) { return Bounds{lo, hi, true, false}; }
/// [lo, hi): e.g. an angle below 90°.
inline Bounds from_below(double lo, double hi) { return Bounds{lo, hi, false, true}; }

/// "expected a number >= 0, found -1" (what the readers and check() say of a number outside its bounds).
std::string bounds_message(const Bounds& b, double found, bool integer);

/// The named values of an enum field: the canonical values in order, their spelling, and the parser (which may
/// accept old spellings and throws vsing::Error naming the choices).
template <class E>
struct Choices {
  std::vector<E> values;
  std::function<std::string(E)> name;
  std::function<E(const std::string&)> parse;
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (E e : values) out.push_back(name(e));
    return out;
  }
};
template <class E>
Choices<E> choices(std::vector<E> values, std::string (*name)(E), E (*parse)(const std::string&)) {
  return Choices<E>{std::move(values), name, parse};
}

enum class FieldKind { Number, Integer, Flag, Choice, Text, Section, Custom };

/// One field as documents, grids and help texts see it.
struct FieldInfo {
  std::string path;        ///< dotted key from the struct's root, e.g. "active_vision.adaptive.power"
  FieldKind kind = FieldKind::Number;
  std::string type;        ///< "number", "integer", "true/false", "choice", "text", "mapping", or the custom's type
  std::string unit, doc;
  std::string default_text;  ///< the default as a scenario writes it ("" for sections, "none" for optional numbers)
  std::string allowed;       ///< "> 0", "in [1, 100000]", "trace, det, ...", or ""
  std::vector<std::string> choices;  ///< Choice fields: the canonical names
  Bounds bounds;
  bool optional = false;     ///< an optional number: absent means none
};

namespace detail {

template <class T>
using Bare = std::remove_const_t<T>;

inline std::string join_path(const std::string& prefix, const char* key) { return prefix.empty() ? key : prefix + "." + key; }

/// Lists the fields with their defaults (visiting a default-constructed instance).
struct FieldLister {
  std::string prefix;
  std::vector<FieldInfo>* out;
  FieldInfo& add(const char* key, FieldKind kind, std::string type, const char* unit, const char* doc) {
    FieldInfo f;
    f.path = join_path(prefix, key);
    f.kind = kind;
    f.type = std::move(type);
    f.unit = unit ? unit : "";
    f.doc = doc ? doc : "";
    out->push_back(std::move(f));
    return out->back();
  }
  template <class D>
  void number(const char* key, D& x, Bounds b, const char* unit, const char* doc) {
    FieldInfo& f = add(key, FieldKind::Number, "number", unit, doc);
    f.bounds = b;
    f.allowed = b.text();
    if constexpr (std::is_same_v<Bare<D>, std::optional<double>>) {
      f.optional = true;
      f.default_text = x ? format_number(*x) : "none";
    } else {
      f.default_text = format_number(x);
    }
  }
  template <class I>
  void integer(const char* key, I& x, Bounds b, const char* unit, const char* doc) {
    FieldInfo& f = add(key, FieldKind::Integer, "integer", unit, doc);
    f.bounds = b;
    f.allowed = b.text();
    f.default_text = std::to_string(x);
  }
  template <class B>
  void flag(const char* key, B& x, const char* doc) {
    add(key, FieldKind::Flag, "true/false", "", doc).default_text = x ? "true" : "false";
  }
  template <class E>
  void choice(const char* key, E& x, const Choices<Bare<E>>& c, const char* doc) {
    FieldInfo& f = add(key, FieldKind::Choice, "choice", "", doc);
    f.choices = c.names();
    f.default_text = c.name(x);
    for (std::size_t i = 0; i < f.choices.size(); ++i) f.allowed += (i ? ", " : "") + f.choices[i];
  }
  template <class S>
  void text(const char* key, S& x, const char* doc) {
    add(key, FieldKind::Text, "text", "", doc).default_text = x;
  }
  template <class Sub>
  void section(const char* key, Sub& x, const char* doc, const bool* = nullptr) {
    add(key, FieldKind::Section, "mapping", "", doc);
    FieldLister inner{join_path(prefix, key), out};
    Bare<Sub>::schema(x, inner);
  }
  void custom(const char* key, const char* type, const char* doc) { add(key, FieldKind::Custom, type, "", doc); }
};

/// The keys of one level (sections not entered).
struct KeyLister {
  std::vector<std::string>* out;
  template <class D> void number(const char* k, D&, Bounds, const char*, const char*) { out->push_back(k); }
  template <class I> void integer(const char* k, I&, Bounds, const char*, const char*) { out->push_back(k); }
  template <class B> void flag(const char* k, B&, const char*) { out->push_back(k); }
  template <class E, class C> void choice(const char* k, E&, const C&, const char*) { out->push_back(k); }
  template <class S> void text(const char* k, S&, const char*) { out->push_back(k); }
  template <class Sub> void section(const char* k, Sub&, const char*, const bool* = nullptr) { out->push_back(k); }
  void custom(const char* k, const char*, const char*) { out->push_back(k); }
};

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

/// The canonical name of a value of the choice field at `target` (old spellings through its parser).
struct ChoiceCanonicalizer {
  std::string prefix, target, value;
  std::optional<std::string>* out;
  template <class D> void number(const char*, D&, Bounds, const char*, const char*) {}
  template <class I> void integer(const char*, I&, Bounds, const char*, const char*) {}
  template <class B> void flag(const char*, B&, const char*) {}
  template <class E>
  void choice(const char* key, E&, const Choices<Bare<E>>& c, const char*) {
    if (join_path(prefix, key) != target) return;
    try {
      *out = c.name(c.parse(value));
    } catch (const Error&) {
      *out = std::nullopt;
    }
  }
  template <class S> void text(const char*, S&, const char*) {}
  template <class Sub>
  void section(const char* key, Sub& x, const char*, const bool* = nullptr) {
    ChoiceCanonicalizer inner{join_path(prefix, key), target, value, out};
    Bare<Sub>::schema(x, inner);
  }
  void custom(const char*, const char*, const char*) {}
};

}  // namespace detail

/// Every field of T, depth first in declaration order, with the defaults of T{}.
template <class T>
std::vector<FieldInfo> fields_of() {
  const T defaults{};
  std::vector<FieldInfo> out;
  detail::FieldLister v{"", &out};
  T::schema(defaults, v);
  return out;
}

/// The keys of T's own level, in declaration order (what a reader allows).
template <class T>
std::vector<std::string> keys_of() {
  const T defaults{};
  std::vector<std::string> out;
  detail::KeyLister v{&out};
  T::schema(defaults, v);
  return out;
}

/// The field at a dotted path, if T has one.
template <class T>
std::optional<FieldInfo> find_field(const std::string& path) {
  for (auto& f : fields_of<T>())
    if (f.path == path) return f;
  return std::nullopt;
}

/// The canonical spelling of `value` for the choice field at dotted `path` of T (old spellings accepted), or
/// none when the value is not one of its choices or `path` is not a choice field.
template <class T>
std::optional<std::string> canonical_choice(const std::string& path, const std::string& value) {
  const T defaults{};
  std::optional<std::string> out;
  detail::ChoiceCanonicalizer v{"", path, value, &out};
  T::schema(defaults, v);
  return out;
}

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
