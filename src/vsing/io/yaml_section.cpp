// YAML sections with field-level errors.
#include "vsing/io/yaml_section.h"

#include <cmath>
#include <cstdlib>

namespace vsing {

YamlSection::YamlSection(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlSection YamlSection::load_file(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), 0, "", "no such file");
  try {
    return YamlSection(YAML::LoadFile(file.string()), file.string(), "");
  } catch (const YAML::Exception& e) {
    throw InputError(file.string(), e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
}

YamlSection YamlSection::parse(const std::string& text, const std::string& source_name) {
  try {
    return YamlSection(YAML::Load(text), source_name, "");
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
}

int YamlSection::line() const {
  const auto m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

void YamlSection::fail(const std::string& message) const { throw InputError(file_, line(), path_, message); }

void YamlSection::fail(const std::string& key, const std::string& message) const {
  int ln = line();
  if (node_.IsMap() && node_[key]) {
    const auto m = node_[key].Mark();
    if (m.line >= 0) ln = m.line + 1;
  }
  throw InputError(file_, ln, sub(key), message);
}

bool YamlSection::has(const std::string& key) const { return node_.IsMap() && node_[key] && !node_[key].IsNull(); }

YamlSection YamlSection::child(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping (key: value pairs)");
  if (!has(key)) fail(key, "missing field");
  return YamlSection(node_[key], file_, sub(key));
}

std::optional<YamlSection> YamlSection::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<YamlSection> YamlSection::items() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<YamlSection> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

double YamlSection::as_number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string s = node_.Scalar();
  const char* b = s.c_str();
  char* e = nullptr;
  const double v = std::strtod(b, &e);
  if (s.empty() || e != b + s.size()) fail("expected a number, found '" + s + "'");
  if (!std::isfinite(v)) fail("expected a finite number, found '" + s + "'");
  return v;
}

std::string YamlSection::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> YamlSection::as_numbers() const {
  std::vector<double> v;
  for (const auto& it : items()) v.push_back(it.as_number());
  return v;
}

Vec3 YamlSection::as_vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers [x, y, z]");
  const auto v = as_numbers();
  return Vec3(v[0], v[1], v[2]);
}

double YamlSection::number(const std::string& key) const { return child(key).as_number(); }
double YamlSection::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlSection::positive(const std::string& key, double fallback, bool allow_zero) const {
  const double v = number(key, fallback);
  if (allow_zero ? !(v >= 0) : !(v > 0))
    fail(key, std::string("expected a number ") + (allow_zero ? ">= 0" : "> 0") + ", found " + std::to_string(v));
  return v;
}

long YamlSection::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 9e15) fail(key, "expected an integer, found " + child(key).as_string());
  return static_cast<long>(v);
}
long YamlSection::integer(const std::string& key, long fallback) const { return has(key) ? integer(key) : fallback; }

std::string YamlSection::string(const std::string& key) const { return child(key).as_string(); }
std::string YamlSection::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool YamlSection::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string s = string(key);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(key, "expected true or false, found '" + s + "'");
}

Vec3 YamlSection::vec3(const std::string& key) const { return child(key).as_vec3(); }
std::vector<double> YamlSection::numbers(const std::string& key) const { return child(key).as_numbers(); }

void YamlSection::allow_only(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a mapping (key: value pairs)");
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const auto m = it->first.Mark();
      throw InputError(file_, m.line >= 0 ? m.line + 1 : line(), sub(k), "unknown field (allowed here: " + list + ")");
    }
  }
}

}  // namespace vsing
