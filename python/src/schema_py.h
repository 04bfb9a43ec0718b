// The options' and results' schemas (vsing/core/schema.h) on the Python side, with no JSON in between:
// keyword arguments read into an options struct with the module's argument errors (read_kwargs: TypeError for a
// wrong type, ValueError for a value outside its bounds, both naming the key), the fields as dicts for
// docstrings (fields_list), one results struct as a dict (to_dict: numbers as float, integers as int, flags as
// bool, choices by their canonical names, texts, sections as dicts), or a list of rows as a dict of numpy
// columns (columns_of: float64, int64 for integers and flags, str arrays for choices and texts). Custom fields
// are the caller's: `custom(key, row)` gives their value (a std::variant<std::string, long long> for a column).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common.h"
#include "vsing/config/schema.h"

namespace vsing::py {

namespace py = pybind11;

namespace detail {

struct DictWriter {
  py::dict* d;
  void number(const char* key, const double& x, config::Bounds, const char*, const char*) { (*d)[key] = x; }
  void number(const char* key, const std::optional<double>& x, config::Bounds, const char*, const char*) {
    if (x) (*d)[key] = *x;
  }
  template <class I>
  void integer(const char* key, const I& x, config::Bounds, const char*, const char*) { (*d)[key] = x; }
  void flag(const char* key, const bool& x, const char*) { (*d)[key] = x; }
  template <class E>
  void choice(const char* key, const E& x, const config::Choices<E>& c, const char*) { (*d)[key] = c.name(x); }
  void text(const char* key, const std::string& x, const char*) { (*d)[key] = x; }
  template <class Sub>
  void section(const char* key, const Sub& x, const char*, const bool* presence = nullptr) {
    if (presence && !*presence) return;
    py::dict inner;
    DictWriter w{&inner};
    Sub::schema(x, w);
    (*d)[key] = inner;
  }
  void custom(const char*, const char*, const char*) {}
};

struct Column {
  enum Kind { Real, Integer, Text } kind;
  std::string key;
  std::vector<double> reals;
  std::vector<long long> ints;
  py::list texts;
};

// Visits one row, appending its values to the columns (made at the first row, in the schema's order).
template <class Row, class Custom>
struct ColumnAppender {
  std::vector<Column>* cols;
  const Row* row;
  const Custom* derive;
  std::size_t k = 0;
  Column& at(const char* key, Column::Kind kind) {
    if (k == cols->size()) cols->push_back(Column{kind, key, {}, {}, py::list()});
    return (*cols)[k++];
  }
  void number(const char* key, const double& x, config::Bounds, const char*, const char*) { at(key, Column::Real).reals.push_back(x); }
  template <class I>
  void integer(const char* key, const I& x, config::Bounds, const char*, const char*) {
    at(key, Column::Integer).ints.push_back(static_cast<long long>(x));
  }
  void flag(const char* key, const bool& x, const char*) { at(key, Column::Integer).ints.push_back(x); }
  template <class E>
  void choice(const char* key, const E& x, const config::Choices<E>& c, const char*) { at(key, Column::Text).texts.append(c.name(x)); }
  void text(const char* key, const std::string& x, const char*) { at(key, Column::Text).texts.append(x); }
  void custom(const char* key, const char*, const char*) {
    const std::variant<std::string, long long> v = (*derive)(key, *row);
    if (const auto* s = std::get_if<std::string>(&v))
      at(key, Column::Text).texts.append(*s);
    else
      at(key, Column::Integer).ints.push_back(std::get<long long>(v));
  }
};

struct KwargsReader {
  py::dict d;
  std::string prefix;
  std::vector<std::string>* used;
  bool bounds = true;  ///< false: types only, the library checks the values (and names them as it does for the CLI)
  std::string at(const char* key) const { return prefix.empty() ? key : prefix + "." + key; }
  py::object get(const char* key) const {
    if (!d.contains(key)) return py::object();
    if (prefix.empty()) used->push_back(key);
    return d[py::str(key)];
  }
  void number(const char* key, double& x, config::Bounds b, const char*, const char*) {
    if (auto o = get(key)) x = checked(key, real_arg(o, at(key)), b);
  }
  void number(const char* key, std::optional<double>& x, config::Bounds b, const char*, const char*) {
    if (auto o = get(key)) x = o.is_none() ? std::optional<double>() : std::optional<double>(checked(key, real_arg(o, at(key)), b));
  }
  template <class I>
  void integer(const char* key, I& x, config::Bounds b, const char*, const char*) {
    if (auto o = get(key)) {
      const long long lo = b.bounded_below() ? static_cast<long long>(std::ceil(b.lo)) : -(1LL << 53);
      const long long hi = b.bounded_above() ? static_cast<long long>(std::floor(b.hi)) : (1LL << 53);
      x = static_cast<I>(int_arg(o, at(key), lo, hi));
    }
  }
  void flag(const char* key, bool& x, const char*) {
    if (auto o = get(key)) x = bool_arg(o, at(key));
  }
  template <class E>
  void choice(const char* key, E& x, const config::Choices<E>& c, const char*) {
    if (auto o = get(key)) {
      const std::string s = str_arg(o, at(key));
      try {
        x = c.parse(s);
      } catch (const Error& e) {
        throw ArgumentError(at(key) + ": " + e.what());
      }
    }
  }
  void text(const char* key, std::string& x, const char*) {
    if (auto o = get(key)) x = str_arg(o, at(key));
  }
  template <class Sub>
  void section(const char* key, Sub& x, const char*, bool* presence = nullptr) {
    auto o = get(key);
    if (!o) return;
    if (!py::isinstance<py::dict>(o)) throw py::type_error(at(key) + ": expected a dict");
    std::vector<std::string> inner_used;
    KwargsReader r{o.cast<py::dict>(), at(key), &inner_used, bounds};
    Sub::schema(x, r);
    check_keys(r.d, config::keys_of<Sub>(), at(key));
    if (presence) *presence = true;
  }
  void custom(const char*, const char*, const char*) {}

  double checked(const char* key, double v, const config::Bounds& b) const {
    if (bounds && !b.contains(v)) throw ArgumentError(at(key) + ": " + config::bounds_message(b, v, false));
    return v;
  }
  static void check_keys(const py::dict& d, const std::vector<std::string>& allowed, const std::string& where) {
    for (const auto& kv : d) {
      const std::string k = py::str(kv.first);
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw py::type_error((where.empty() ? "" : where + ": ") + "unexpected keyword '" + k + "', expected one of " + list);
      }
    }
  }
};

template <class T>
py::array_t<T> owned_array(std::vector<T>&& v) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(static_cast<py::ssize_t>(owned->size()), owned->data(), owner);
}

}  // namespace detail

/// The schema's fields of `o` as a dict (custom fields left to the caller).
template <class T>
py::dict to_dict(const T& o) {
  py::dict d;
  detail::DictWriter w{&d};
  T::schema(o, w);
  return d;
}

/// `rows` as columns named by the schema's keys, in its order: numpy arrays that own their numbers (no copy
/// after the rows are read), str arrays for texts. `custom(key, row)` → std::variant<std::string, long long>.
template <class T, class Custom>
py::dict columns_of(const std::vector<T>& rows, const Custom& custom) {
  std::vector<detail::Column> cols;
  if (rows.empty()) {  // the keys alone: empty columns of the schema's kinds (custom ones as float64)
    const T defaults{};
    auto none = [](const std::string&, const T&) -> std::variant<std::string, long long> { return 0LL; };
    detail::ColumnAppender<T, decltype(none)> a{&cols, &defaults, &none};
    T::schema(defaults, a);
    for (auto& c : cols) c.reals.clear(), c.ints.clear(), c.texts = py::list();
  }
  for (const T& r : rows) {
    detail::ColumnAppender<T, Custom> a{&cols, &r, &custom};
    T::schema(r, a);
  }
  py::dict d;
  const py::object array = py::module_::import("numpy").attr("array");
  for (auto& c : cols) {
    switch (c.kind) {
      case detail::Column::Real: d[py::str(c.key)] = detail::owned_array(std::move(c.reals)); break;
      case detail::Column::Integer: d[py::str(c.key)] = detail::owned_array(std::move(c.ints)); break;
      case detail::Column::Text: d[py::str(c.key)] = array(c.texts, py::arg("dtype") = "str"); break;
    }
  }
  return d;
}

/// Reads the keyword arguments `kwargs` into `out` by T's schema (absent keys keep their values). `custom`
/// keys of the schema are not read (the caller binds them); a key T does not declare is a TypeError listing
/// the ones it does.
/// With `check_bounds` false only the types are checked: the values go to a library function that checks them
/// (and reports them as it does for the CLI).
template <class T>
void read_kwargs(const py::dict& kwargs, T& out, const std::vector<std::string>& not_keywords = {}, bool check_bounds = true) {
  std::vector<std::string> used;
  detail::KwargsReader r{kwargs, "", &used, check_bounds};
  T::schema(out, r);
  std::vector<std::string> allowed;
  for (const auto& f : config::fields_of<T>())
    if (f.path.find('.') == std::string::npos && f.kind != config::FieldKind::Custom &&
        std::find(not_keywords.begin(), not_keywords.end(), f.path) == not_keywords.end())
      allowed.push_back(f.path);
  detail::KwargsReader::check_keys(kwargs, allowed, "");
}

/// The fields of T as a list of dicts {key, type, default, allowed, unit, doc} (docstrings, help()).
template <class T>
py::list fields_list(const std::vector<std::string>& skip = {}) {
  py::list out;
  for (const auto& f : config::fields_of<T>()) {
    if (f.kind == config::FieldKind::Custom || std::find(skip.begin(), skip.end(), f.path) != skip.end()) continue;
    py::dict d;
    d["key"] = f.path, d["type"] = f.type, d["default"] = f.default_text, d["allowed"] = f.allowed;
    d["unit"] = f.unit, d["doc"] = f.doc;
    out.append(d);
  }
  return out;
}

}  // namespace vsing::py
