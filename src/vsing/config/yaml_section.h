// Reading one section of a YAML scenario with field-level errors: every value knows its file, line and
// dotted path (e.g. "sweep.maps[1].resolution"), and unknown keys are errors, not silently ignored.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/types.h"
#include "vsing/io/input_error.h"

namespace vsing {

class YamlSection {
 public:
  YamlSection(YAML::Node node, std::string file, std::string path);
  /// Parses a YAML file; InputError on a missing file or a syntax error (with its line).
  static YamlSection load_file(const std::filesystem::path& file);
  static YamlSection parse(const std::string& text, const std::string& source_name);

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  bool has(const std::string& key) const;
  /// A required map member; InputError "missing field" when absent.
  YamlSection child(const std::string& key) const;
  std::optional<YamlSection> optional_child(const std::string& key) const;
  /// Elements of this sequence node (InputError unless it is a sequence).
  std::vector<YamlSection> items() const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  /// A number > 0 (or >= 0 with allow_zero).
  double positive(const std::string& key, double fallback, bool allow_zero = false) const;
  long integer(const std::string& key, long fallback) const;
  long integer(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string string(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  Vec3 vec3(const std::string& key) const;
  std::vector<double> numbers(const std::string& key) const;

  /// This node as a scalar of the given kind.
  double as_number() const;
  std::string as_string() const;
  Vec3 as_vec3() const;
  std::vector<double> as_numbers() const;

  /// InputError naming the first key not in `allowed` (and listing the allowed ones).
  void allow_only(const std::vector<std::string>& allowed) const;
  /// Throws InputError at this node (or at member `key`) with `message`.
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Runs `check` (an options struct's check(), which throws InputError("", 0, field, ...)) and moves its
  /// error to this section's file, the key's line and dotted path.
  template <class F>
  void check(F&& check_fn) const {
    try {
      check_fn();
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      fail(e.field(), e.message());
    }
  }

 private:
  std::string sub(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace vsing
