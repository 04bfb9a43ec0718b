// Reading an options struct from a scenario section by its schema (schema.h): the allowed keys, each value's
// type and bounds, errors at the key's file, line and dotted path; sections read recursively.
#pragma once

#include <string>
#include <vector>

#include "vsing/config/schema.h"
#include "vsing/config/yaml_section.h"

namespace vsing::config {

namespace detail {

struct YamlReader {
  const YamlSection& s;
  template <class D>
  void number(const char* key, D& x, Bounds b, const char*, const char*) {
    if (!s.has(key)) return;
    const double v = s.number(key);
    if (!b.contains(v)) s.fail(key, bounds_message(b, v, false));
    x = v;
  }
  template <class I>
  void integer(const char* key, I& x, Bounds b, const char*, const char*) {
    if (!s.has(key)) return;
    const long v = s.integer(key);
    if (!b.contains(static_cast<double>(v))) s.fail(key, bounds_message(b, static_cast<double>(v), true));
    x = static_cast<I>(v);
  }
  void flag(const char* key, bool& x, const char*) { x = s.boolean(key, x); }
  template <class E>
  void choice(const char* key, E& x, const Choices<E>& c, const char*) {
    if (!s.has(key)) return;
    const std::string name = s.string(key);
    try {
      x = c.parse(name);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      s.fail(key, e.what());
    }
  }
  void text(const char* key, std::string& x, const char*) { x = s.string(key, x); }
  template <class Sub>
  void section(const char* key, Sub& x, const char*, bool* presence = nullptr);
  void custom(const char*, const char*, const char*) {}
};

}  // namespace detail

/// Reads the fields of T that `s` gives into `out` (the others keep their values): InputError at the key for
/// an unknown key (one of T's keys or `extra_keys` is allowed), a value of the wrong type, a number outside its
/// bounds, an unknown choice. Custom fields are left to the caller.
template <class T>
void read_yaml(const YamlSection& s, T& out, const std::vector<std::string>& extra_keys = {}) {
  std::vector<std::string> keys = keys_of<T>();
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  s.allow_only(keys);
  detail::YamlReader r{s};
  T::schema(out, r);
}

template <class Sub>
void detail::YamlReader::section(const char* key, Sub& x, const char*, bool* presence) {
  if (!s.has(key)) return;
  const YamlSection child = s.child(key);
  if (presence) *presence = true;
  read_yaml(child, x);
}

}  // namespace vsing::config
