// The JSON manifest every run writes beside its outputs: what was produced, with which versions, how long
// each stage took, and the options it resolved.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsing/io/output_file.h"

namespace vsing {

class Manifest {
 public:
  explicit Manifest(const std::string& command);
  /// Records an output file (path relative to the run directory), its kind (csv, pcd, ply, png, json, ...).
  void add_output(const std::string& relative_path, const std::string& kind, const std::string& description);
  /// Records `f` with its path under `prefix` ("validate/" for a stage's outputs in a run's manifest).
  void add_output(const OutputFile& f, const std::string& prefix = "");
  void set_timing(const std::string& stage, double seconds);
  nlohmann::json& json() { return j_; }
  const nlohmann::json& json() const { return j_; }
  /// Writes the manifest atomically (pretty-printed).
  void write(const std::filesystem::path& file) const;

 private:
  nlohmann::json j_;
};

/// The outputs a manifest lists: its "outputs" as (path, kind, description). Throws InputError naming `file`
/// and the field ("outputs", "outputs[3].path") unless the manifest is a JSON object whose "outputs" (when
/// present) is a list of objects with a string "path" (relative, inside the directory) and string "kind" /
/// "description" when given.
std::vector<OutputFile> manifest_outputs(const nlohmann::json& manifest, const std::string& file);

/// Reads and checks a manifest (read_input_file: a regular file of at most 64 MB; JSON; manifest_outputs()).
/// Throws InputError naming the file and what is wrong.
nlohmann::json read_manifest(const std::filesystem::path& file);

/// Before `command` writes into `dir` again: when the previous manifest.json there is one of the same
/// command (a rerun: its outputs are the ones this run replaces), it is removed, then each output it
/// listed that is still a regular file vsing may replace (check_output_file(): no link, no FIFO, none of the
/// command's inputs), reached without a link below `dir`. What the run then writes is all its manifest
/// lists, and nothing the earlier run wrote is left looking current (an interrupted rerun leaves no
/// manifest). Another command's manifest and outputs (cylinder --samples DIR -o DIR after a sweep) are
/// left alone: they are that command's current results. A manifest vsing cannot read (not JSON, bad
/// shape) removes nothing but itself. Returns the number of outputs removed.
int retire_previous_outputs(const std::filesystem::path& dir, const std::string& command);

/// vsing's version string and the versions of the libraries compiled into the core.
nlohmann::json build_versions();

/// Writes a JSON value atomically, pretty-printed, doubles with 17 significant digits.
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j);

}  // namespace vsing
