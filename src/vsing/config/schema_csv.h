// Writing a results struct as one CSV row by its schema (schema.h), the columns being its keys in order
// (csv_header): numbers with 17 significant digits (format_double: non-finite as nan / inf / -inf), integers,
// flags as 1 / 0, choices by their canonical names, texts as they are; a custom field is a derived column whose
// value the caller gives, `derive(key)` → std::variant<std::string, long long>. Sections are not columns.
#pragma once

#include <ostream>
#include <string>
#include <variant>

#include "vsing/config/schema.h"
#include "vsing/io/csv.h"

namespace vsing::config {

namespace detail {
template <class Derive>
struct CsvRowWriter {
  std::ostream& os;
  const Derive& derive;
  bool first = true;
  std::ostream& next() {
    if (!first) os << ',';
    first = false;
    return os;
  }
  void number(const char*, const double& x, Bounds, const char*, const char*) { next() << format_double(x); }
  template <class I>
  void integer(const char*, const I& x, Bounds, const char*, const char*) { next() << x; }
  void flag(const char*, const bool& x, const char*) { next() << (x ? 1 : 0); }
  template <class E>
  void choice(const char*, const E& x, const Choices<E>& c, const char*) { next() << c.name(x); }
  void text(const char*, const std::string& x, const char*) { next() << x; }
  void custom(const char* key, const char*, const char*) {
    const std::variant<std::string, long long> v = derive(key);
    std::visit([this](const auto& value) { next() << value; }, v);
  }
};
}  // namespace detail

/// The header line of T's rows (no newline): its keys joined by ','.
template <class T>
std::string csv_header() {
  std::string h;
  for (const auto& k : keys_of<T>()) h += (h.empty() ? "" : ",") + k;
  return h;
}

/// One row of `row` (no newline); `derive(key)` gives the custom columns' values.
template <class T, class Derive>
void write_csv_row(std::ostream& os, const T& row, const Derive& derive) {
  detail::CsvRowWriter<Derive> w{os, derive};
  T::schema(row, w);
}

}  // namespace vsing::config
