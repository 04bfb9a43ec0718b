// Results structs to Python by their schema (vsing/config/schema.h), with no JSON in between: one struct as a
// dict (to_dict: numbers as float, integers as int, flags as bool, choices by their canonical names, texts,
// sections as dicts), or a list of rows as a dict of numpy columns (columns_of: float64, int64 for integers and
// flags, str arrays for choices and texts). Custom fields are the caller's: `custom(key, row)` gives their value
// (a std::variant<std::string, long long> for a column).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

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

}  // namespace vsing::py
