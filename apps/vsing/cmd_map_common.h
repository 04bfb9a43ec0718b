// Pieces shared by `vsing sweep` and `vsing merge`: engine options, the pictures and the manifest entries
// of a finished map.
#pragma once

#include <iostream>

#include "command.h"
#include "vsing/io/atomic_file.h"
#include "vsing/map/map_spec_json.h"
#include "vsing/map/sweep.h"
#include "vsing/map/sweep_json.h"

#include <sstream>

namespace vsing::app {

inline map::SweepOptions sweep_options(int threads, const std::string& shard, long max_chunks, bool keep_parts,
                                       const std::string& formats) {
  map::SweepOptions so;
  so.threads = threads;
  so.max_chunks = max_chunks;
  so.keep_parts = keep_parts;
  if (!shard.empty()) {
    const Shard sh = parse_shard(shard);
    so.shard_index = sh.index, so.shard_count = sh.count;
  }
  so.pcd = so.ply = so.csv = false;
  std::string f;
  std::istringstream in(formats);
  while (std::getline(in, f, ',')) {
    if (f == "pcd") so.pcd = true;
    else if (f == "ply") so.ply = true;
    else if (f == "csv") so.csv = true;
    else if (f.empty()) throw InputError("command line", 0, "--formats", "found '" + formats + "' with an empty item, expected a list of pcd, ply, csv");
    else throw InputError("command line", 0, "--formats", "unknown format '" + f + "': expected pcd, ply, csv");
  }
  // A map with no output at all would be computed, counted as done and written nowhere.
  if (!so.pcd && !so.ply && !so.csv)
    throw InputError("command line", 0, "--formats", "found '" + formats + "', expected at least one of pcd, ply, csv");
  return so;
}

inline void add_map_engine_options(CLI::App* sub, int& threads, std::string& shard, long& max_chunks, bool& keep_parts,
                                   std::string& formats, bool& no_figures) {
  add_threads_option(sub, threads);
  sub->add_option("--shard", shard, "compute only shard i of N (i/N, 0-based); join with vsing merge");
  sub->add_option("--max-chunks", max_chunks, "compute at most this many chunks, then stop with exit code 2 (rerun to continue)")
      ->check(integer_at_least(1))->default_str("all");  // 0 would stop before any work and report it as progress
  sub->add_flag("--keep-parts", keep_parts, "keep <map>.parts/ (the chunk files) after assembling the outputs");
  sub->add_option("--formats", formats, "outputs: any of pcd,ply,csv");
  add_no_figures_flag(sub, no_figures, "no PNG heat maps for planar maps");
}

/// Heat maps of a planar map (analysis/map_heatmaps.py) and the manifest entries (paths prefixed by
/// `prefix`); returns the map's data files. The PNGs enter the manifest once drawn (inside a FigureBatch:
/// when it is waited for), so `manifest` must outlive the batch.
inline std::vector<std::pair<std::string, std::string>> finish_map(const map::MapRun& r, const std::filesystem::path& dir,
                                                                    Manifest& manifest, bool pictures,
                                                                    const std::string& prefix = "") {
  auto files = r.outputs;
  std::sort(files.begin(), files.end());
  for (const auto& f : files) manifest.add_output(prefix + f.first, f.second, "map '" + r.name + "'");
  if (pictures && r.summary.planar && std::filesystem::exists(dir / (r.name + ".pcd"))) {
    run_analysis_script("map_heatmaps.py", {(dir / (r.name + ".pcd")).string(), (dir / (r.name + ".summary.json")).string(),
                                            (dir / r.name).string()},
                        [&manifest, dir, prefix, name = r.name] {
                          std::vector<std::string> pngs;
                          for (const auto& e : std::filesystem::directory_iterator(dir)) {
                            const std::string fn = e.path().filename().string();
                            if (fn.rfind(name + ".heat_", 0) == 0 && e.path().extension() == ".png") pngs.push_back(fn);
                          }
                          std::sort(pngs.begin(), pngs.end());
                          for (const auto& fn : pngs) manifest.add_output(prefix + fn, "png", "map '" + name + "'");
                        });
  }
  return files;
}

inline void print_map_summary(std::ostream& os, const map::MapRun& r) {
  os << "vsing: map '" << r.name << "': " << r.samples << " samples (" << r.chunks_computed << "/" << r.chunks_total
     << " chunks computed now), " << r.summary.valid << " valid, " << r.summary.singular << " singular";
  if (const auto& m = r.summary.min_sigma_min)
    os << ", min σ_min " << m->value << " at " << nlohmann::json{m->position.x(), m->position.y(), m->position.z()}.dump();
  os << "\n";
}

}  // namespace vsing::app
