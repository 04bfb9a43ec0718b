// `vsing merge`: joins the shards of a sweep (`vsing sweep --shard i/N`) into the whole maps.
#include "cmd_map_common.h"

namespace vsing::app {
namespace {

struct MergeCli {
  std::vector<std::string> dirs;
  std::string out, formats = "pcd,ply,csv", shard;
  int threads = 0;
  long max_chunks = -1;
  bool keep_parts = true, no_figures = false;
  nlohmann::json options;  ///< as given and defaulted (saved in the manifest)
};

void run_merge(const MergeCli& o) {
  const map::SweepOptions so = sweep_options(o.threads, "", -1, true, o.formats);  // the options first
  std::vector<std::filesystem::path> dirs(o.dirs.begin(), o.dirs.end());
  std::vector<std::string> names;
  for (const auto& d : dirs) {
    if (!std::filesystem::is_directory(d)) throw InputError(d.string(), 0, "", "not a directory, expected a shard output directory");
    for (const auto& n : map::maps_with_parts(d))
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  if (names.empty()) throw InputError(o.dirs.front(), 0, "", "no <map>.parts directory found in the shard directories");
  std::sort(names.begin(), names.end());
  const std::filesystem::path out(o.out);
  for (const auto& n : names) map::check_map_outputs(n, out);  // before anything is removed or written
  const auto claim = claim_output_dir(out, "merge");
  clean_stale_temporaries(out);
  Manifest manifest("merge");
  manifest.json()["shards"] = o.dirs;
  manifest.json()["options"] = o.options;
  for (const auto& n : names) {
    const map::MapRun r = map::merge_map(n, dirs, out, so);
    finish_map(r, out, manifest, !o.no_figures && so.pcd);
    print_map_summary(std::cerr, r);
  }
  manifest.write(out / "manifest.json");
}

CommandRegistrar reg(22, [](CLI::App& root) {
  auto o = std::make_shared<MergeCli>();
  auto* sub = root.add_subcommand("merge", "join the shards of a sweep (vsing sweep --shard i/N) into whole maps");
  sub->add_option("shards", o->dirs, "shard output directories")->required();
  sub->add_option("-o,--output", o->out, "output DIRECTORY")->required();
  sub->add_option("--formats", o->formats, "outputs: any of pcd,ply,csv");
  add_no_figures_flag(sub, o->no_figures, "no PNG heat maps for planar maps");
  add_threads_option(sub, o->threads, true);
  sub->callback([o, sub] {
    o->options = options_json(*sub);
    run_merge(*o);
  });
});

}  // namespace
}  // namespace vsing::app
