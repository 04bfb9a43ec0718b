// The options' schemas (vsing/config/schema.h) on the Python side: keyword arguments read into an options
// struct with the module's argument errors (TypeError for a wrong type, ValueError for a value outside its
// bounds, both naming the key), and the fields as dicts for docstrings. One declaration serves the YAML
// reader, the JSON writer and these.
#pragma once

#include <string>
#include <vector>

#include "common.h"
#include "vsing/config/schema.h"

namespace vsing::py {

namespace schema_detail {

struct KwargsReader {
  py::dict d;
  std::string prefix;
  std::vector<std::string>* used;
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
    KwargsReader r{o.cast<py::dict>(), at(key), &inner_used};
    Sub::schema(x, r);
    check_keys(r.d, config::keys_of<Sub>(), at(key));
    if (presence) *presence = true;
  }
  void custom(const char*, const char*, const char*) {}

  double checked(const char* key, double v, const config::Bounds& b) const {
    if (!b.contains(v)) throw ArgumentError(at(key) + ": " + config::bounds_message(b, v, false));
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

}  // namespace schema_detail

/// Reads the keyword arguments `kwargs` into `out` by T's schema (absent keys keep their values). `custom`
/// keys of the schema are not read (the caller binds them); a key T does not declare is a TypeError listing
/// the ones it does.
template <class T>
void read_kwargs(const py::dict& kwargs, T& out, const std::vector<std::string>& not_keywords = {}) {
  std::vector<std::string> used;
  schema_detail::KwargsReader r{kwargs, "", &used};
  T::schema(out, r);
  std::vector<std::string> allowed;
  for (const auto& f : config::fields_of<T>())
    if (f.path.find('.') == std::string::npos && f.kind != config::FieldKind::Custom &&
        std::find(not_keywords.begin(), not_keywords.end(), f.path) == not_keywords.end())
      allowed.push_back(f.path);
  schema_detail::KwargsReader::check_keys(kwargs, allowed, "");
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
