// YAML sections with field-level errors.
#include "vsing/config/yaml_section.h"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "vsing/core/format_number.h"
#include "vsing/io/input_file.h"

namespace vsing {

namespace {
// Structure checks yaml-cpp's node API cannot make (it keeps the first of two equal keys and ignores a
// second document): one pass over the parser's events, linear in the text even with aliases.
class StructureCheck : public YAML::EventHandler {
 public:
  static constexpr int kMaxDepth = 64;
  explicit StructureCheck(std::string source) : source_(std::move(source)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m, nullptr); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
    // An alias shares a node: harmless to read here, but the merge key and "billion laughs" documents make it
    // a way to blow up what later code walks; scenarios are small enough to spell out.
    fail(m, "", "YAML aliases (*name) are not supported in a scenario, expected the values written out");
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(m, &value);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m, false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m, true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map = false, key_next = true;
    std::set<std::string> keys;
    std::string path;
  };
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& field, const std::string& message) const {
    throw InputError(source_, m.line >= 0 ? m.line + 1 : 0, field, message);
  }
  // Bookkeeping of the parent for one child node; `scalar` is the node's text when it is a scalar key.
  void node(const YAML::Mark& m, const std::string* scalar) {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (!f.map) return;
    if (f.key_next && scalar) {
      const std::string field = f.path.empty() ? *scalar : f.path + "." + *scalar;
      if (!f.keys.insert(*scalar).second) fail(m, field, "duplicate key, expected each key once in a mapping");
      last_key_ = field;
    } else if (f.key_next) {
      last_key_ = f.path;
    }
    f.key_next = !f.key_next;
  }
  void open(const YAML::Mark& m, bool map) {
    const bool is_value = !frames_.empty() && frames_.back().map && !frames_.back().key_next;
    const std::string path = is_value ? last_key_ : frames_.empty() ? std::string() : frames_.back().path;
    node(m, nullptr);
    if (static_cast<int>(frames_.size()) >= kMaxDepth)
      fail(m, path, "nesting deeper than " + std::to_string(kMaxDepth) + " levels, expected a scenario's few levels");
    Frame f;
    f.map = map;
    f.path = path;
    frames_.push_back(std::move(f));
  }
  std::string source_, last_key_;
  std::vector<Frame> frames_;
};

void check_structure(const std::string& text, const std::string& source_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  StructureCheck check(source_name);
  int docs = 0;
  while (parser.HandleNextDocument(check)) {
    if (++docs > 1) {
      // The parser does not expose where a document starts: the second one opens at the first '---' line
      // after content, or at the second '---' when the text itself opens with one.
      int line = 0, ln = 0, markers = 0;
      bool content = false, opened_with_marker = false;
      std::istringstream lines(text);
      std::string l;
      while (std::getline(lines, l)) {
        ++ln;
        if (l.rfind("---", 0) == 0) {
          if (!content && markers == 0) opened_with_marker = true;
          if (++markers == (opened_with_marker ? 2 : 1)) {
            line = ln;
            break;
          }
        } else if (l.find_first_not_of(" \t\r") != std::string::npos && l[l.find_first_not_of(" \t\r")] != '#') {
          content = true;
        }
      }
      throw InputError(source_name, line, "", "a second YAML document ('---'), expected a single document");
    }
  }
}
}  // namespace

YamlSection::YamlSection(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlSection YamlSection::load_file(const std::filesystem::path& file) {
  // A scenario is a few kilobytes: 64 MiB is far beyond any real one and bounds what a wrong path costs.
  return parse(read_input_file(file, std::uintmax_t(64) << 20), file.string());
}

YamlSection YamlSection::parse(const std::string& text, const std::string& source_name) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source_name, 0, "", "NUL byte in the text, expected a YAML text file");
  try {
    check_structure(text, source_name);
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
    fail(key, std::string("expected a number ") + (allow_zero ? ">= 0" : "> 0") + ", found " + format_number(v));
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
