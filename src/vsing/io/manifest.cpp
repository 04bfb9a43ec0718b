// Run manifests.
#include "vsing/io/manifest.h"

#include <Eigen/Core>
#include <ctime>
#include <yaml-cpp/yaml.h>

#include "vsing/core/eigen6.h"
#include "vsing/io/atomic_file.h"

#ifndef VSING_VERSION
#define VSING_VERSION "0.1.0"
#endif

namespace vsing {

nlohmann::json build_versions() {
  nlohmann::json v;
  v["vsing"] = VSING_VERSION;
  v["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
               std::to_string(EIGEN_MINOR_VERSION);
  v["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                       "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  v["compiler"] = std::string("gcc ") + __VERSION__;
  v["kernels"] = eigen6_isa();  // the instruction set of the batched 6×6 kernels (same bytes on each)
  return v;
}

Manifest::Manifest(const std::string& command) {
  j_["command"] = command;
  j_["versions"] = build_versions();
  j_["outputs"] = nlohmann::json::array();
  j_["timings_s"] = nlohmann::json::object();
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  j_["started_utc"] = buf;
}

void Manifest::add_output(const std::string& relative_path, const std::string& kind, const std::string& description) {
  j_["outputs"].push_back({{"path", relative_path}, {"kind", kind}, {"description", description}});
}

void Manifest::set_timing(const std::string& stage, double seconds) { j_["timings_s"][stage] = seconds; }

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j) {
  write_file_atomic(file, j.dump(2) + "\n");
}

void Manifest::write(const std::filesystem::path& file) const { write_json_atomic(file, j_); }

}  // namespace vsing
