// One output file of a run: what a writer returns (write_reconstruction, a campaign's outputs) and what a
// manifest lists (Manifest::add_output, manifest_outputs), one type for both.
#pragma once

#include <string>

namespace vsing {

struct OutputFile {
  std::string path;         ///< relative to the directory it was written in (a manifest may add a prefix)
  std::string kind;         ///< csv, pcd, ply, png, json, ...
  std::string description;  ///< one line for the manifest and the report
};

}  // namespace vsing
