// Chunked, resumable, sharded, deterministic sweeps and the streaming assembly of their outputs.
#include "vsing/map/sweep.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "vsing/config/schema_json.h"
#include "vsing/export/cloud_stream.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"
#include "vsing/io/input_file.h"
#include "vsing/io/manifest.h"
#include "vsing/io/memory_budget.h"
#include "vsing/core/cancel.h"
#include "vsing/runtime/progress.h"
#include "vsing/runtime/thread_count.h"
#include "vsing/map/map_spec_json.h"
#include "vsing/map/sample.h"
#include "vsing/map/sweep_chunk_json.h"
#include "vsing/map/sweep_json.h"
#include "vsing/io/checksum.h"

namespace vsing::map {

namespace fs = std::filesystem;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 2: each chunk's stats carry its FNV-1a 64; 3: and the hash of the parts spec it was made for
constexpr const char* kPartsFormat = "vsing-map-parts 3";

std::string chunk_stem(std::uint64_t c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "chunk-%08llu", static_cast<unsigned long long>(c));
  return buf;
}

nlohmann::json read_json(const fs::path& p) {
  const std::string text = read_input_file(p, std::uintmax_t(16) << 20);  // a spec or stats file is a few kB
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw Error("'" + p.string() + "' is not valid JSON (" + e.what() + "): remove it to recompute");
  }
}

using Stats = ChunkStats;

nlohmann::json parts_spec(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera) {
  const std::uint64_t n = spec.grid.size();
  return {{"format", kPartsFormat}, {"map", to_json(spec)}, {"scene", scene_json(ctx, camera)}, {"samples", n},
          {"chunks", (n + spec.chunk_size - 1) / spec.chunk_size}};
}

// The hash every chunk's stats carry: the whole parts spec (map, scene, chunking), as spec.json holds it.
std::string spec_hash(const nlohmann::json& pspec) { return hex64(fnv1a64(pspec.dump())); }

// The final outputs of a map, by file name.
std::vector<std::string> final_names(const std::string& name) {
  return {name + ".pcd", name + ".ply", name + ".csv", name + ".summary.json"};
}

// The map's final outputs and heat maps present in `dir`.
std::vector<fs::path> stale_outputs(const fs::path& dir, const std::string& name) {
  std::vector<fs::path> v;
  for (const auto& f : final_names(name)) v.push_back(dir / f);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return v;
  const std::string prefix = name + ".heat_";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string fn = e.path().filename().string();
    if (fn.rfind(prefix, 0) == 0 && e.path().extension() == ".png") v.push_back(e.path());
  }
  return v;
}

void remove_stale_outputs(const fs::path& dir, const std::string& name) {
  check_map_outputs(name, dir);
  for (const auto& f : stale_outputs(dir, name)) remove_output_file(f);
}

bool chunk_done(const fs::path& parts, std::uint64_t c) { return fs::exists(parts / (chunk_stem(c) + ".stats.json")); }

// Computes chunk c and persists it: records first, then the stats file that marks it finished.
void compute_chunk(const SampleEvaluator& ev, const MapSpec& spec, const std::string& hash, std::uint64_t c,
                   const fs::path& parts, Progress& progress) {
  const std::uint64_t n = spec.grid.size(), lo = c * spec.chunk_size, hi = std::min(n, lo + spec.chunk_size);
  const std::size_t nf = ev.field_count(), rec = 3 + nf;
  std::vector<float> buf(static_cast<std::size_t>(hi - lo) * rec);
  // Blocks of samples: the batched metrics need several orientations at once (sample.h).
  constexpr std::uint64_t kBlock = 256;
  std::vector<double> rows(static_cast<std::size_t>(kBlock) * nf), keys(3 * kBlock);
  std::vector<Vec3> centres(kBlock);
  Stats st(nf);
  std::uint64_t since = 0;
  for (std::uint64_t b = lo; b < hi; b += kBlock) {
    const std::size_t count = static_cast<std::size_t>(std::min(kBlock, hi - b));
    ev.evaluate(b, count, rows.data(), centres.data(), keys.data());
    for (std::size_t s = 0; s < count; ++s) {
      const std::uint64_t i = b + s;
      const Vec3& p = centres[s];
      const double* row = &rows[s * nf];
      const double* key = &keys[3 * s];
      float* r = &buf[static_cast<std::size_t>(i - lo) * rec];
      r[0] = static_cast<float>(p.x()), r[1] = static_cast<float>(p.y()), r[2] = static_cast<float>(p.z());
      for (std::size_t f = 0; f < nf; ++f) r[3 + f] = static_cast<float>(row[f]);
      st.add_sample(i, p, row, key);
    }
    since += count;
    if (since >= 4096) progress.add(since), since = 0;
  }
  progress.add(since);
  {
    AtomicFile f(parts / (chunk_stem(c) + ".bin"), std::ios::out | std::ios::binary);
    const std::string_view bytes(reinterpret_cast<const char*>(buf.data()), buf.size() * sizeof(float));
    f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.commit();
    st.checksum = hex64(fnv1a64(bytes));
  }
  st.spec = hash;
  write_json_atomic(parts / (chunk_stem(c) + ".stats.json"), st.to_json());
}

// Shard i of N: a contiguous block of chunks.
std::pair<std::uint64_t, std::uint64_t> shard_chunks(std::uint64_t m, int i, int n) {
  return {m * static_cast<std::uint64_t>(i) / static_cast<std::uint64_t>(n),
          m * static_cast<std::uint64_t>(i + 1) / static_cast<std::uint64_t>(n)};
}

// A map's summary from the statistics of all its samples (no outputs): what assemble writes and sample_map returns.
MapSummary summary_of(const std::string& name, std::uint64_t samples, double singular_threshold, bool planar,
                      const std::vector<std::string>& fields, const Stats& total) {
  MapSummary sm;
  sm.map = name;
  sm.samples = samples;
  sm.valid = total.valid;
  sm.singular = total.singular;
  sm.singular_threshold = singular_threshold;
  sm.planar = planar;
  if (std::isfinite(total.min_sigma)) sm.min_sigma_min = SigmaMinimum{total.min_sigma, total.min_index, total.min_pos};
  sm.fields = fields;
  for (std::size_t f = 0; f < fields.size(); ++f) sm.ranges.emplace_back(total.fmin[f], total.fmax[f]);
  return sm;
}

// Streams the chunks (located by `chunk_path`) into the final outputs, then writes the summary last.
MapRun assemble(const nlohmann::json& pspec, const std::function<fs::path(std::uint64_t)>& chunk_path,
                const fs::path& out_dir, const SweepOptions& opts) {
  const nlohmann::json& mj = pspec.at("map");
  const std::string name = mj.at("name");
  const std::vector<std::string> fields = mj.at("fields");
  // The spec's singular_threshold and chunk_size, read (and checked) as the scenario keys are.
  MapSampling sampling;
  config::from_json(mj, sampling);
  const std::uint64_t n = pspec.at("samples"), m = pspec.at("chunks"), cs = sampling.chunk_size;
  const std::size_t nf = fields.size(), rec = 3 + nf;
  MapRun run;
  run.name = name, run.samples = n, run.chunks_total = m, run.chunks_present = m;
  Stats total(nf);
  CloudStreamWriter cloud(out_dir / name, n, fields, CloudFormats{opts.pcd, opts.ply, opts.csv});
  std::vector<float> buf;
  ChunkLayout layout;
  layout.fields = fields;
  layout.spec = spec_hash(pspec);
  for (std::uint64_t c = 0; c < m; ++c) {
    const fs::path bin = chunk_path(c);
    const std::uint64_t count = std::min(n, (c + 1) * cs) - c * cs;
    const std::uintmax_t bytes = count * rec * sizeof(float);
    // Read with the size the spec gives (a larger file is refused before it is read whole).
    const std::string raw_bytes = read_input_file(bin, bytes);
    fs::path stats = bin;
    stats.replace_extension(".stats.json");
    layout.first = c * cs, layout.count = count;
    total.merge(check_chunk(raw_bytes, read_json(stats), layout, bin.string(), stats.string()));
    buf.resize(static_cast<std::size_t>(count * rec));
    std::memcpy(buf.data(), raw_bytes.data(), static_cast<std::size_t>(bytes));
    cloud.write(buf.data(), count);
  }
  for (const auto& ext : cloud.commit()) run.outputs.push_back({name + "." + ext, ext});
  MapSummary& sm = run.summary;
  sm = summary_of(name, n, sampling.singular_threshold, mj.at("grid").contains("u"), fields, total);
  for (const auto& o : run.outputs) sm.outputs.push_back(o.first);
  // The file also records what the map was (from the spec the chunks were made with) for its readers.
  nlohmann::json s = to_json(sm);
  s["grid"] = mj.at("grid");
  s["orientation"] = mj.at("orientation");
  s["scene"] = pspec.at("scene");
  write_json_atomic(out_dir / (name + ".summary.json"), s);
  run.outputs.push_back({name + ".summary.json", "json"});
  run.complete = true;
  return run;
}
}  // namespace

void check_map_outputs(const std::string& name, const fs::path& out_dir) {
  // Every one is checked before the first is removed: a link at one of the names (slice.csv -> elsewhere)
  // refuses the run with nothing removed or written.
  for (const auto& f : stale_outputs(out_dir, name)) check_output_file(f);
  check_output_subdir(out_dir / (name + ".parts"));
}

MapSize map_size(const MapSpec& spec, const SweepOptions& opts) {
  MapSize z;
  z.samples = checked_sample_count(spec.grid, "", 0, "map '" + spec.name + "'");
  z.chunks = (z.samples + spec.chunk_size - 1) / spec.chunk_size;
  const std::uint64_t values = z.samples * (3 + spec.fields.size());  // <= 1e12 × a few hundred: no overflow
  z.part_bytes = 4 * values;
  z.output_bytes = (opts.pcd ? 4 * values : 0) + (opts.ply ? 4 * values : 0) + (opts.csv ? 12 * values : 0);
  return z;
}

namespace {
// Refuses a map whose chunk count or output cannot be handled, and states its size: before any file of it
// is written.
void check_map_size(const MapSpec& spec, const fs::path& out_dir, const SweepOptions& opts) {
  const MapSize z = map_size(spec, opts);
  if (z.chunks > kMaxChunks)
    throw InputError("", 0, "map '" + spec.name + "'",
                     std::to_string(z.samples) + " samples in chunks of " + std::to_string(spec.chunk_size) + " make " +
                         std::to_string(z.chunks) + " chunk files, expected at most " + std::to_string(kMaxChunks) +
                         ": raise chunk_size (--chunk-size) to at least " +
                         std::to_string((z.samples + kMaxChunks - 1) / kMaxChunks));
  const bool whole = opts.shard_count == 1;
  const std::uint64_t mine = opts.shard_count > 1 ? z.part_bytes / static_cast<std::uint64_t>(opts.shard_count) + 1 : z.part_bytes;
  const std::uint64_t need = mine + (whole ? z.output_bytes : 0);
  if (opts.log)
    *opts.log << "vsing: map '" << spec.name << "': " << z.samples << " samples in " << z.chunks << " chunks; about "
              << human_bytes(static_cast<double>(need)) << " on disk while it runs ("
              << human_bytes(static_cast<double>(mine)) << " of chunk files"
              << (whole ? ", " + human_bytes(static_cast<double>(z.output_bytes)) + " of outputs" : std::string()) << ")\n";
  std::error_code ec;
  const fs::space_info sp = fs::space(out_dir, ec);
  // Chunks already on disk from an interrupted run are part of `need` but not of what is still to write:
  // the check is conservative by at most the map's own chunk files.
  if (!ec && need > sp.available)
    throw Error("map '" + spec.name + "' needs about " + human_bytes(static_cast<double>(need)) + " of disk, '" +
                out_dir.string() + "' has " + human_bytes(static_cast<double>(sp.available)) +
                " free: free space, write fewer formats (--formats), lower the resolution, or shard it "
                "(--shard i/N into one directory per machine, then vsing merge)");
}
}  // namespace

void check_resumable(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera,
                     const fs::path& out_dir) {
  check_map_outputs(spec.name, out_dir);
  const fs::path parts = out_dir / (spec.name + ".parts");
  const fs::path spec_file = parts / "spec.json";
  const nlohmann::json pspec = parts_spec(spec, ctx, camera);
  if (!fs::exists(spec_file)) return;
  if (read_json(spec_file) != pspec)
    throw Error("'" + parts.string() + "' holds chunks of a different sweep of map '" + spec.name +
                "' (other grid, fields, scene or chunk size): remove that directory to start over");
  // Every finished chunk is checked (size, checksum, spec hash, counts) before the first output is removed:
  // a refusal leaves the previous map as it was.
  ChunkLayout layout;
  layout.fields = pspec.at("map").at("fields").get<std::vector<std::string>>();
  layout.spec = spec_hash(pspec);
  const std::uint64_t n = pspec.at("samples"), mc = pspec.at("chunks"), cs = spec.chunk_size;
  for (std::uint64_t c = 0; c < mc; ++c) {
    if (!chunk_done(parts, c)) continue;
    const fs::path bin = parts / (chunk_stem(c) + ".bin"), stats = parts / (chunk_stem(c) + ".stats.json");
    layout.first = c * cs, layout.count = std::min(n, (c + 1) * cs) - c * cs;
    const std::string raw = read_input_file(bin, layout.count * (3 + layout.fields.size()) * sizeof(float));
    (void)check_chunk(raw, read_json(stats), layout, bin.string(), stats.string());
  }
}

MapRun run_map(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera,
               const fs::path& out_dir, const SweepOptions& opts) {
  spec.check();  // a spec built in code gets the parser's checks (InputError naming the member)
  if (opts.shard_count < 1 || opts.shard_index < 0 || opts.shard_index >= opts.shard_count)
    throw Error("shard " + std::to_string(opts.shard_index) + "/" + std::to_string(opts.shard_count) +
                " is out of range: expected i/N with 0 <= i < N");
  if (spec.fov && !camera) throw Error("map '" + spec.name + "': a field-of-view check needs camera intrinsics");
  // The refusal of another sweep's chunks comes before anything is removed: a refused rerun leaves the
  // previous map untouched.
  check_resumable(spec, ctx, camera, out_dir);
  ensure_writable_dir(out_dir);
  check_map_size(spec, out_dir, opts);
  const nlohmann::json pspec = parts_spec(spec, ctx, camera);
  const fs::path parts = out_dir / (spec.name + ".parts");
  const fs::path spec_file = parts / "spec.json";
  const bool resuming = fs::exists(spec_file);  // its fingerprint was checked by check_resumable above
  const std::string hash = spec_hash(pspec);
  remove_stale_outputs(out_dir, spec.name);
  ensure_writable_subdir(parts);
  if (!resuming) write_json_atomic(spec_file, pspec);
  const std::uint64_t m = pspec.at("chunks");
  MapRun run;
  run.name = spec.name, run.samples = spec.grid.size(), run.chunks_total = m;
  const auto [c0, c1] = shard_chunks(m, opts.shard_index, opts.shard_count);
  std::vector<std::uint64_t> pending;
  std::uint64_t pending_samples = 0;
  for (std::uint64_t c = c0; c < c1; ++c)
    if (!chunk_done(parts, c)) {
      if (opts.max_chunks >= 0 && pending.size() >= static_cast<std::size_t>(opts.max_chunks)) break;
      pending.push_back(c);
      pending_samples += std::min(run.samples, (c + 1) * spec.chunk_size) - c * spec.chunk_size;
    }
  SampleEvaluator ev(spec, ctx, camera);
  {
    Progress progress("sweep " + spec.name, pending_samples, opts.progress && progress_enabled());
    const int threads = clamp_threads(opts.threads);  // a library caller may ask for any count
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    try {
      arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pending.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t k = r.begin(); k != r.end(); ++k) compute_chunk(ev, spec, hash, pending[k], parts, progress);
        });
      });
    } catch (const GeometryError&) {
      // A geometric problem of the spec itself (a look-at target on a sample): the chunks of this sweep are
      // worthless, and keeping them would make the corrected sweep refuse to start.
      std::error_code ec;
      fs::remove_all(parts, ec);
      throw;
    }
    progress.finish();
  }
  run.chunks_computed = pending.size();
  for (std::uint64_t c = 0; c < m; ++c) run.chunks_present += chunk_done(parts, c);
  if (opts.shard_count > 1 || run.chunks_present < m) return run;
  run = assemble(pspec, [&](std::uint64_t c) { return parts / (chunk_stem(c) + ".bin"); }, out_dir, opts);
  run.chunks_computed = pending.size();
  if (!opts.keep_parts) fs::remove_all(parts);
  return run;
}

MapSamples sample_map(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera, int threads) {
  spec.check();  // a spec built in code gets the parser's checks, as run_map's
  if (spec.fov && !camera) throw Error("map '" + spec.name + "': a field-of-view check needs camera intrinsics");
  const SampleEvaluator ev(spec, ctx, camera);
  const std::uint64_t n = spec.grid.size();
  const std::size_t nf = ev.field_count();
  if (n > kMaxInMemorySamples)
    throw InputError("", 0, "resolution", std::to_string(n) + " samples do not fit in memory here, expected at most " +
                                              std::to_string(kMaxInMemorySamples) + " (vsing sweep writes a large map to disk in chunks)");
  // The columns and the centres (doubles), refused before a std::bad_alloc (or the kernel's OOM killer) does
  // it less kindly: the commands' limit ($VSING_MEMORY_LIMIT lowers it).
  check_memory("", "resolution", static_cast<double>(n) * static_cast<double>(nf + 3) * sizeof(double),
               std::to_string(n) + " samples of " + std::to_string(nf) + " fields",
               "fewer samples or fields (vsing sweep writes a large map to disk in chunks)");
  MapSamples out;
  out.centres.resize(3 * n);
  out.fields.assign(nf, std::vector<double>(n));
  // Groups of kGroup samples, evaluated by blocks of the engine's size (the batched metrics see as many
  // poses), each group's statistics merged in sample order: the values and the summary do not depend on
  // the thread count. A cone map evaluates K orientations per sample, so its blocks are cut to about 4096
  // orientations, the cancel token polled between them.
  constexpr std::uint64_t kBlock = 256, kGroup = 4096;
  const std::uint64_t groups = (n + kGroup - 1) / kGroup;
  const std::size_t per = spec.orientation.kind == OrientationKind::Cone ? static_cast<std::size_t>(spec.orientation.count) : 1;
  const std::size_t sub = std::max<std::size_t>(1, std::min<std::size_t>(kBlock, 4096 / per));
  std::vector<ChunkStats> stats(groups, ChunkStats(nf));
  const CancelToken* cancel = current_cancel_token();
  const int workers = clamp_threads(threads);
  tbb::task_arena arena(workers > 0 ? workers : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, groups, 1), [&](const tbb::blocked_range<std::uint64_t>& r) {
      std::vector<double> rows(kBlock * nf), keys(3 * kBlock);
      std::vector<Vec3> centres(kBlock);
      for (std::uint64_t g = r.begin(); g != r.end(); ++g) {
        ChunkStats& st = stats[g];
        for (std::uint64_t lo = g * kGroup; lo < std::min(n, (g + 1) * kGroup); lo += kBlock) {
          const std::size_t count = static_cast<std::size_t>(std::min(kBlock, n - lo));
          for (std::size_t s0 = 0; s0 < count; s0 += sub) {
            throw_if_cancelled(cancel);
            const std::size_t m = std::min(sub, count - s0);
            ev.evaluate(lo + s0, m, rows.data() + s0 * nf, centres.data() + s0, keys.data() + 3 * s0);
          }
          for (std::size_t s = 0; s < count; ++s) {
            const std::uint64_t i = lo + s;
            st.add_sample(i, centres[s], &rows[s * nf], &keys[3 * s]);
            for (int k = 0; k < 3; ++k) out.centres[3 * i + k] = centres[s][k];
            for (std::size_t f = 0; f < nf; ++f) out.fields[f][i] = rows[s * nf + f];
          }
        }
      }
    });
  });
  ChunkStats total(nf);
  for (const auto& st : stats) total.merge(st);
  out.summary = summary_of(spec.name, n, spec.singular_threshold, spec.grid.planar(), spec.fields, total);
  return out;
}

std::vector<std::string> maps_with_parts(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string fn = e.path().filename().string();
    const std::string suffix = ".parts";
    if (e.is_directory() && fn.size() > suffix.size() && fn.compare(fn.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        fs::exists(e.path() / "spec.json"))
      names.push_back(fn.substr(0, fn.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

MapRun merge_map(const std::string& name, const std::vector<fs::path>& shard_dirs, const fs::path& out_dir,
                 const SweepOptions& opts) {
  std::optional<nlohmann::json> pspec;
  fs::path first;
  std::vector<fs::path> parts_dirs;
  for (const auto& d : shard_dirs) {
    const fs::path parts = d / (name + ".parts");
    if (!fs::exists(parts / "spec.json")) continue;
    const nlohmann::json j = read_json(parts / "spec.json");
    if (!pspec) {
      pspec = j, first = parts;
    } else if (j != *pspec) {
      throw Error("shards disagree on map '" + name + "': '" + parts.string() + "' and '" + first.string() +
                  "' hold different sweeps");
    }
    parts_dirs.push_back(parts);
  }
  if (!pspec) throw Error("no shard directory holds parts of map '" + name + "'");
  const std::uint64_t m = pspec->at("chunks");
  std::vector<fs::path> where(m);
  for (std::uint64_t c = 0; c < m; ++c) {
    for (const auto& p : parts_dirs)
      if (chunk_done(p, c)) {
        where[c] = p / (chunk_stem(c) + ".bin");
        break;
      }
    if (where[c].empty())
      throw Error("map '" + name + "': chunk " + std::to_string(c) + " of " + std::to_string(m) +
                  " is in none of the shard directories (a shard is missing or unfinished)");
  }
  ensure_writable_dir(out_dir);
  remove_stale_outputs(out_dir, name);
  return assemble(*pspec, [&](std::uint64_t c) { return where[c]; }, out_dir, opts);
}

}  // namespace vsing::map
