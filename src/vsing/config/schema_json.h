// Writing an options or results struct as JSON by its schema (schema.h): numbers, integers, flags, choices by
// their canonical names, texts, sections as objects (a section whose presence flag is off is left out, an
// optional number that is none likewise). Custom fields are left to the caller.
#pragma once

#include <nlohmann/json.hpp>

#include "vsing/config/schema.h"

namespace vsing::config {

namespace detail {
struct JsonWriter {
  nlohmann::json* j;
  void number(const char* key, const double& x, Bounds, const char*, const char*) { (*j)[key] = x; }
  void number(const char* key, const std::optional<double>& x, Bounds, const char*, const char*) {
    if (x) (*j)[key] = *x;
  }
  template <class I>
  void integer(const char* key, const I& x, Bounds, const char*, const char*) { (*j)[key] = x; }
  void flag(const char* key, const bool& x, const char*) { (*j)[key] = x; }
  template <class E>
  void choice(const char* key, const E& x, const Choices<E>& c, const char*) { (*j)[key] = c.name(x); }
  void text(const char* key, const std::string& x, const char*) { (*j)[key] = x; }
  template <class Sub>
  void section(const char* key, const Sub& x, const char*, const bool* presence = nullptr) {
    if (presence && !*presence) return;
    nlohmann::json inner = nlohmann::json::object();
    JsonWriter w{&inner};
    Sub::schema(x, w);
    (*j)[key] = std::move(inner);
  }
  void custom(const char*, const char*, const char*) {}
};
/// Reads back what JsonWriter wrote (a resumed sweep's state, a manifest): present keys only; a value of
/// the wrong type or outside its bounds is an InputError at its dotted key.
struct JsonReader {
  const nlohmann::json* j;
  std::string prefix;
  std::string at(const char* key) const { return join_path(prefix, key); }
  const nlohmann::json* get(const char* key) const {
    const auto it = j->find(key);
    return it == j->end() || it->is_null() ? nullptr : &*it;
  }
  double read_number(const char* key, const nlohmann::json& x, Bounds b, bool integer) const {
    if (!x.is_number()) throw InputError("", 0, at(key), "expected a number");
    const double v = x.get<double>();
    if (!b.contains(v) || (integer && v != std::floor(v))) throw InputError("", 0, at(key), bounds_message(b, v, integer));
    return v;
  }
  void number(const char* key, double& x, Bounds b, const char*, const char*) {
    if (const auto* v = get(key)) x = read_number(key, *v, b, false);
  }
  void number(const char* key, std::optional<double>& x, Bounds b, const char*, const char*) {
    if (const auto* v = get(key)) x = read_number(key, *v, b, false);
  }
  template <class I>
  void integer(const char* key, I& x, Bounds b, const char*, const char*) {
    if (const auto* v = get(key)) x = static_cast<I>(read_number(key, *v, b, true));
  }
  void flag(const char* key, bool& x, const char*) {
    if (const auto* v = get(key)) {
      if (!v->is_boolean()) throw InputError("", 0, at(key), "expected true or false");
      x = v->get<bool>();
    }
  }
  template <class E>
  void choice(const char* key, E& x, const Choices<E>& c, const char*) {
    if (const auto* v = get(key)) {
      if (!v->is_string()) throw InputError("", 0, at(key), "expected one of the names");
      try {
        x = c.parse(v->get<std::string>());
      } catch (const InputError&) {
        throw;
      } catch (const Error& e) {
        throw InputError("", 0, at(key), e.what());
      }
    }
  }
  void text(const char* key, std::string& x, const char*) {
    if (const auto* v = get(key)) {
      if (!v->is_string()) throw InputError("", 0, at(key), "expected a string");
      x = v->get<std::string>();
    }
  }
  template <class Sub>
  void section(const char* key, Sub& x, const char*, bool* presence = nullptr) {
    const auto* v = get(key);
    if (!v) return;
    if (!v->is_object()) throw InputError("", 0, at(key), "expected an object");
    if (presence) *presence = true;
    JsonReader r{v, at(key)};
    Sub::schema(x, r);
  }
  void custom(const char*, const char*, const char*) {}
};
}  // namespace detail

/// Reads the keys of `j` that T declares into `out` (the others keep their values); InputError (no file) at
/// the dotted key of a value of the wrong type or outside its bounds.
template <class T>
void from_json(const nlohmann::json& j, T& out) {
  if (!j.is_object()) throw InputError("", 0, "", "expected a JSON object");
  detail::JsonReader r{&j, ""};
  T::schema(out, r);
}

template <class T>
nlohmann::json to_json(const T& o) {
  nlohmann::json j = nlohmann::json::object();
  detail::JsonWriter w{&j};
  T::schema(o, w);
  return j;
}

}  // namespace vsing::config
