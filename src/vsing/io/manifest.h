// The JSON manifest every run writes beside its outputs: what was produced, with which versions, how long
// each stage took, and the options it resolved.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace vsing {

class Manifest {
 public:
  explicit Manifest(const std::string& command);
  /// Records an output file (path relative to the run directory), its kind (csv, pcd, ply, png, json, ...).
  void add_output(const std::string& relative_path, const std::string& kind, const std::string& description);
  void set_timing(const std::string& stage, double seconds);
  nlohmann::json& json() { return j_; }
  const nlohmann::json& json() const { return j_; }
  /// Writes the manifest atomically (pretty-printed).
  void write(const std::filesystem::path& file) const;

 private:
  nlohmann::json j_;
};

/// vsing's version string and the versions of the libraries compiled into the core.
nlohmann::json build_versions();

/// Writes a JSON value atomically, pretty-printed, doubles with 17 significant digits.
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace vsing
