// Run manifests.
#include "vsing/io/manifest.h"

#include <Eigen/Core>
#include <ctime>
#include <yaml-cpp/yaml.h>

#include "vsing/core/eigen6.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"
#include "vsing/io/input_file.h"

#include <sys/stat.h>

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

void Manifest::add_output(const OutputFile& f, const std::string& prefix) {
  add_output(prefix + f.path, f.kind, f.description);
}

void Manifest::set_timing(const std::string& stage, double seconds) { j_["timings_s"][stage] = seconds; }

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j) {
  write_file_atomic(file, j.dump(2) + "\n");
}

void Manifest::write(const std::filesystem::path& file) const { write_json_atomic(file, j_); }

std::vector<OutputFile> manifest_outputs(const nlohmann::json& m, const std::string& file) {
  if (!m.is_object()) throw InputError(file, 0, "", std::string("the manifest is a JSON ") + m.type_name() + ", expected an object");
  std::vector<OutputFile> v;
  if (!m.contains("outputs")) return v;
  const nlohmann::json& o = m["outputs"];
  if (!o.is_array()) throw InputError(file, 0, "outputs", std::string("found a ") + o.type_name() + ", expected a list of {path, kind, description}");
  for (std::size_t i = 0; i < o.size(); ++i) {
    const std::string at = "outputs[" + std::to_string(i) + "]";
    const nlohmann::json& e = o[i];
    if (!e.is_object()) throw InputError(file, 0, at, std::string("found a ") + e.type_name() + ", expected {path, kind, description}");
    OutputFile me;
    for (const auto& [key, dst] : {std::pair<const char*, std::string*>{"path", &me.path}, {"kind", &me.kind}, {"description", &me.description}}) {
      if (!e.contains(key)) {
        if (std::string(key) == "path") throw InputError(file, 0, at + ".path", "missing, expected the output's path");
        continue;
      }
      if (!e[key].is_string()) throw InputError(file, 0, at + "." + key, std::string("found a ") + e[key].type_name() + ", expected a string");
      *dst = e[key].get<std::string>();
    }
    const std::filesystem::path p(me.path);
    bool inside = !me.path.empty() && p.is_relative();
    for (const auto& part : p) inside = inside && part != "..";
    if (!inside) throw InputError(file, 0, at + ".path", "found '" + me.path.substr(0, 80) + "', expected a relative path inside the directory");
    v.push_back(std::move(me));
  }
  return v;
}

nlohmann::json read_manifest(const std::filesystem::path& file) {
  const std::string text = read_input_file(file, std::uintmax_t(64) << 20);
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError(file.string(), 0, "", "not valid JSON, expected a vsing manifest");
  (void)manifest_outputs(j, file.string());
  return j;
}

int retire_previous_outputs(const std::filesystem::path& dir, const std::string& command) {
  const std::filesystem::path file = dir / "manifest.json";
  struct stat st {};
  if (::lstat(file.c_str(), &st) != 0) return 0;
  std::vector<OutputFile> old;
  if (S_ISREG(st.st_mode)) {
    try {
      const nlohmann::json m = read_manifest(file);
      if (!m.contains("command") || m["command"] != command) return 0;  // another command's results stay
      old = manifest_outputs(m, file.string());
    } catch (const InputError&) {
      old.clear();  // not a manifest vsing can read: it names nothing to remove
    }
  }
  remove_output_file(file);  // a link or a FIFO at the manifest's name is refused here, before any write
  int removed = 0;
  for (const auto& e : old) {
    // No link on the way below `dir`: a listed "maps/x.csv" with maps -> elsewhere is not followed.
    std::filesystem::path p = dir;
    bool plain = true;
    const std::filesystem::path rel(e.path);
    for (auto it = rel.begin(); it != rel.end() && plain; ++it) {
      p /= *it;
      struct stat s {};
      if (::lstat(p.c_str(), &s) != 0) plain = false;  // gone already
      else if (std::next(it) != rel.end() && !S_ISDIR(s.st_mode)) plain = false;
      else if (std::next(it) == rel.end() && !S_ISREG(s.st_mode)) plain = false;
    }
    if (!plain || p == file) continue;
    try {
      removed += remove_output_file(p);
    } catch (const Error&) {
      // one of the command's inputs (cylinder --samples out/slice.pcd -o out): it stays
    }
  }
  return removed;
}

}  // namespace vsing
