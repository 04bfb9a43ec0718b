// The campaign engine: parallel runs, block persistence, records CSV.
#include "vsing/validate/engine.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <limits>
#include <sstream>

#include "vsing/config/schema_csv.h"
#include "vsing/core/cancel.h"
#include "vsing/io/input_file.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/checksum.h"
#include "vsing/io/csv.h"
#include "vsing/runtime/progress.h"
#include "vsing/validate/campaign.h"

namespace vsing::validate {

namespace fs = std::filesystem;

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::Desired: return "desired";
    case Outcome::OtherSolution: return "other_solution";
    case Outcome::NotConverged: return "not_converged";
    case Outcome::BehindCamera: return "behind_camera";
  }
  return "?";
}

Outcome parse_outcome(const std::string& s) {
  for (Outcome o : {Outcome::Desired, Outcome::OtherSolution, Outcome::NotConverged, Outcome::BehindCamera})
    if (to_string(o) == s) return o;
  throw Error("unknown outcome '" + s + "'");
}

const config::Choices<Outcome>& outcome_choices() {
  static const config::Choices<Outcome> c = config::choices<Outcome>(
      {Outcome::Desired, Outcome::OtherSolution, Outcome::NotConverged, Outcome::BehindCamera}, &to_string, &parse_outcome);
  return c;
}

std::variant<std::string, long long> record_column(const Campaign& c, const RunRecord& r, const std::string& key) {
  if (key == "controller") return c.controllers.at(static_cast<std::size_t>(r.controller)).name;
  if (key == "left_fov") return static_cast<long long>(r.fov_exits > 0);
  throw Error("no derived records column '" + key + "'");
}

namespace {
// The records CSV's header: the schema's keys.
std::vector<std::string> record_header() { return config::keys_of<RunRecord>(); }


std::string block_name(long b, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "block_%06ld%s", b, ext);
  return buf;
}

std::string campaign_hash(const Campaign& c) { return hex64(fnv1a64(campaign_fingerprint(c))); }

// A block's seal, written after its files: the campaign's hash, the block's index and task range and the
// FNV-1a 64 of each file. Only a sealed block whose files match is reused.
std::string block_seal(const Campaign& c, const std::string& hash, long b, const std::string& records,
                       const std::string* cloud) {
  const long lo = b * c.block_size, hi = std::min<long>(c.runs(), lo + c.block_size);
  return "vsing-block 1 campaign=" + hash + " index=" + std::to_string(b) + " tasks=" + std::to_string(lo) + "-" +
         std::to_string(hi) + " records=" + hex64(fnv1a64(records)) +
         " cloud=" + (cloud ? hex64(fnv1a64(*cloud)) : std::string("none")) + "\n";
}

// A file vsing wrote must be a regular file (not a link, FIFO, device or directory): named, refused.
void require_regular(const fs::path& f) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(f, ec);
  if (ec || !fs::exists(st) || fs::is_regular_file(st)) return;
  const char* what = fs::is_symlink(st) ? "a symbolic link" : fs::is_fifo(st) ? "a FIFO (named pipe)"
                     : fs::is_directory(st) ? "a directory" : "a special file";
  throw Error(f.string() + ": is " + what + ", expected a regular file vsing wrote (remove it to recompute)");
}

// Why block b in `blocks` cannot be reused ("" when it can): unsealed, another campaign's, another index,
// a file whose checksum does not match its seal.
std::string block_problem(const Campaign& c, const fs::path& blocks, const std::string& hash, long b) {
  const fs::path seal = blocks / block_name(b, ".sum"), rec = blocks / block_name(b, ".csv"),
                 cl = blocks / block_name(b, ".cloud.csv");
  for (const fs::path& f : {seal, rec, cl}) require_regular(f);
  if (!fs::exists(seal)) return fs::exists(rec) ? "not sealed (no " + seal.filename().string() + ")" : "missing";
  if (!fs::exists(rec)) return "its records file is missing";
  const std::string have = read_input_file(seal, 4096);
  const std::string records = read_input_file(rec);
  std::string cloud;
  const bool with_cloud = c.cloud_stride > 0;
  if (with_cloud) {
    if (!fs::exists(cl)) return "its cloud file is missing";
    cloud = read_input_file(cl);
  }
  const std::string want = block_seal(c, hash, b, records, with_cloud ? &cloud : nullptr);
  if (have == want) return "";
  if (have.find("campaign=" + hash + " ") == std::string::npos) return "sealed for another campaign";
  if (have.find(" index=" + std::to_string(b) + " ") == std::string::npos) return "sealed as another block";
  return "its bytes do not match their checksum (edited or damaged)";
}
}  // namespace

void check_campaign_state(const Campaign& c, const fs::path& state_dir, bool compute) {
  const fs::path blocks = state_dir / "blocks";
  check_output_subdir(blocks);  // a link there would put the blocks, and leave them, elsewhere
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(blocks, ec))) return;
  const fs::path fp = blocks / "fingerprint.txt";
  require_regular(fp);
  const std::string hex = campaign_hash(c);
  const std::string want = hex + " runs=" + std::to_string(c.runs()) + " block_size=" + std::to_string(c.block_size) + "\n";
  if (fs::exists(fp)) {
    const std::string have = read_input_file(fp, 4096);  // a FIFO or a huge file here is not a fingerprint
    if (have != want)
      throw Error(blocks.string() + " holds blocks of another campaign (fingerprint " + have.substr(0, 16) +
                  ", this campaign " + hex + "): use a fresh output directory (nothing was changed)");
  }
  // Every entry vsing would read or replace is a regular file; without compute every block must be reusable.
  for (const auto& e : fs::directory_iterator(blocks, ec)) require_regular(e.path());
  if (compute) return;  // a damaged block is computed again (run_campaign), never reused
  const long nb = block_count(c);
  for (long b = 0; b < nb; ++b) {
    const std::string why = block_problem(c, blocks, hex, b);
    if (!why.empty() && why != "missing")
      throw Error((blocks / block_name(b, ".csv")).string() + ": " + why +
                  ": not merged (compute it again: rerun the shard without --merge)");
  }
}

std::vector<std::string> campaign_cloud_fields() { return {"run", "controller", "t", "sigma_min", "distance"}; }

RunRecord run_one(const Campaign& c, long task, PointCloud* cloud) {
  RunRecord r;
  r.controller = static_cast<int>(task / c.count);
  r.run = task % c.count;
  servo::SimConfig sim = c.sim;
  sim.controller = c.controllers.at(static_cast<std::size_t>(r.controller)).config;
  // Store only the steps the cloud takes (every cloud_stride-th and the last): the summary sees them all.
  sim.log_stride = cloud && c.cloud_stride > 0 ? c.cloud_stride : 0;
  const Pose start = start_pose(c, r.run);
  r.start_centre = start.w_c;
  const auto q = start.quaternion();
  r.start_q = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  r.start_distance = c.singular.distance(start.w_c);
  const servo::SimResult res = servo::simulate(sim, start);
  const servo::Summary& s = res.summary;
  r.converged = s.converged;
  r.convergence_time = s.convergence_time;
  r.final_error = s.final_error;
  r.outcome = s.behind_camera ? Outcome::BehindCamera
              : s.at_desired_pose ? Outcome::Desired
              : s.converged ? Outcome::OtherSolution
                            : Outcome::NotConverged;
  r.final_solution = s.final_solution;
  r.desired_solution = s.desired_solution;
  // The cylinder: sign changes and min |ρ − r|; isolated centres: entries into a centre's near-miss ball and
  // the path's distance to the nearest centre (servo::Summary).
  const bool cyl = s.singular_kind == SingularLocus::Kind::Cylinder;
  r.crossings = cyl ? s.crossings : s.near_misses;
  r.min_abs_distance = cyl ? s.min_abs_distance : s.min_singular_distance;
  r.min_sigma_min = s.min_sigma_min;
  r.peak_v_classical = s.peak_v_classical;
  r.peak_v = s.peak_v;
  r.fov_exits = s.fov_exits;
  r.steps = s.steps;
  r.nonfinite = s.nonfinite;
  if (cloud && c.cloud_stride > 0) {
    for (const auto& step : res.trajectory.steps) {
      const double v[5] = {static_cast<double>(r.run), static_cast<double>(r.controller), step.t, step.sigma_min,
                           step.singular_distance};
      cloud->add(step.w_T_c.w_c, v);
    }
  }
  return r;
}

long block_count(const Campaign& c) { return (c.runs() + c.block_size - 1) / c.block_size; }

std::string records_csv(const Campaign& c, const std::vector<RunRecord>& records) {
  std::ostringstream os;
  os << config::csv_header<RunRecord>() << "\n";
  for (const auto& r : records) {
    config::write_csv_row(os, r, [&](const std::string& key) { return record_column(c, r, key); });
    os << "\n";
  }
  return os.str();
}

std::vector<RunRecord> parse_records_csv(const Campaign& c, const std::string& text, const std::string& source) {
  const CsvTable t = CsvTable::parse(text, source);
  if (t.header() != record_header()) throw InputError(source, 1, "", "not a vsing validate records file (unexpected header)");
  std::vector<RunRecord> out;
  out.reserve(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) {
    RunRecord r;
    // format_double writes non-finite numbers as nan / inf / -inf (a run with nonfinite = 1 may have them).
    auto num = [&](int col) {
      const std::string& v = t.cell(i, static_cast<std::size_t>(col));
      if (v == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (v == "inf") return std::numeric_limits<double>::infinity();
      if (v == "-inf") return -std::numeric_limits<double>::infinity();
      return t.number(i, col);
    };
    auto integer = [&](int col) { return static_cast<long>(num(col)); };
    r.controller = static_cast<int>(integer(1));
    if (r.controller < 0 || r.controller >= static_cast<int>(c.controllers.size()) ||
        c.controllers[static_cast<std::size_t>(r.controller)].name != t.cell(i, 0))
      throw InputError(source, t.line_of(i), "controller", "controller '" + t.cell(i, 0) + "' is not in the campaign");
    r.run = integer(2);
    r.start_centre = Vec3(num(3), num(4), num(5));
    r.start_q = Eigen::Vector4d(num(6), num(7), num(8), num(9));
    r.start_distance = num(10);
    r.converged = integer(11) != 0;
    r.convergence_time = num(12);
    r.final_error = num(13);
    try {
      r.outcome = parse_outcome(t.cell(i, 14));
    } catch (const Error& e) {
      throw InputError(source, t.line_of(i), "outcome", e.what());
    }
    r.final_solution = static_cast<int>(integer(15));
    r.desired_solution = static_cast<int>(integer(16));
    r.crossings = static_cast<int>(integer(17));
    r.min_abs_distance = num(18);
    r.min_sigma_min = num(19);
    r.peak_v_classical = num(20);
    r.peak_v = num(21);
    r.fov_exits = static_cast<int>(integer(22));
    r.steps = static_cast<int>(integer(24));
    r.nonfinite = integer(25) != 0;
    out.push_back(r);
  }
  return out;
}

namespace {
PointCloud read_block_cloud(const fs::path& file) {
  const CsvTable t = CsvTable::read(file);
  PointCloud pc;
  pc.field_names = campaign_cloud_fields();
  const std::vector<std::string> want = {"x", "y", "z", "run", "controller", "t", "sigma_min", "distance"};
  if (t.header() != want) throw InputError(file.string(), 1, "", "not a campaign cloud block (unexpected header)");
  pc.reserve(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) {
    // Floats written with 9 significant digits read back exactly.
    pc.xyz.push_back(static_cast<float>(t.number(i, 0)));
    pc.xyz.push_back(static_cast<float>(t.number(i, 1)));
    pc.xyz.push_back(static_cast<float>(t.number(i, 2)));
    for (int f = 0; f < 5; ++f) pc.fields.push_back(static_cast<float>(t.number(i, 3 + f)));
  }
  return pc;
}

void append(PointCloud& dst, const PointCloud& src) {
  dst.xyz.insert(dst.xyz.end(), src.xyz.begin(), src.xyz.end());
  dst.fields.insert(dst.fields.end(), src.fields.begin(), src.fields.end());
}
}  // namespace

EngineResult run_campaign(const Campaign& c, const EngineOptions& o) {
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    throw Error("shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": expected 0 <= i < N");
  EngineResult res;
  res.cloud.field_names = campaign_cloud_fields();
  const long nb = block_count(c);
  fs::path blocks;
  std::string hash;
  if (!o.state_dir.empty()) {
    blocks = o.state_dir / "blocks";
    ensure_writable_subdir(blocks);  // a link there would put the blocks, and leave them, elsewhere
    check_campaign_state(c, o.state_dir, o.compute);
    hash = campaign_hash(c);
    const fs::path fp = blocks / "fingerprint.txt";
    if (!fs::exists(fp))
      write_file_atomic(fp, hash + " runs=" + std::to_string(c.runs()) + " block_size=" + std::to_string(c.block_size) + "\n");
  }
  std::vector<long> mine;
  for (long b = 0; b < nb; ++b)
    if (b % o.shards == o.shard) mine.push_back(b);
  // Which blocks are done already: sealed (the seal is written last), of this campaign, this index, and with
  // every byte as sealed; any other is computed again (or, when merging, reported).
  std::vector<long> todo;
  std::vector<std::string> why_todo;
  for (long b : mine) {
    const std::string why = blocks.empty() ? "missing" : block_problem(c, blocks, hash, b);
    if (!why.empty()) todo.push_back(b), why_todo.push_back(why);
  }
  if (!o.compute && !todo.empty()) {
    std::string list;
    for (std::size_t i = 0; i < todo.size() && i < 8; ++i)
      list += (i ? ", " : "") + block_name(todo[i], ".csv") + (why_todo[i] == "missing" ? "" : " (" + why_todo[i] + ")");
    throw Error("merge: " + std::to_string(todo.size()) + " of " + std::to_string(nb) + " blocks missing in " +
                blocks.string() + " (" + list + (todo.size() > 8 ? ", ..." : "") + "): run the missing shards first");
  }
  std::uint64_t todo_runs = 0;
  for (long b : todo) todo_runs += static_cast<std::uint64_t>(std::min<long>(c.block_size, c.runs() - b * c.block_size));
  Progress progress("validate", todo_runs, o.progress && progress_enabled());
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  const CancelToken* cancel = current_cancel_token();  // the caller's, installed in every task below
  std::size_t ti = 0;
  for (long b : mine) {
    const long lo = b * c.block_size, hi = std::min<long>(c.runs(), lo + c.block_size);
    std::vector<RunRecord> recs;
    PointCloud cloud;
    cloud.field_names = campaign_cloud_fields();
    if (ti < todo.size() && todo[ti] == b) {
      ++ti;
      recs.resize(static_cast<std::size_t>(hi - lo));
      std::vector<PointCloud> clouds(static_cast<std::size_t>(hi - lo));
      arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<long>(lo, hi, 1), [&](const tbb::blocked_range<long>& r) {
          const CancelScope scope(cancel);  // the run's simulation polls it at every step
          for (long t = r.begin(); t != r.end(); ++t) {
            throw_if_cancelled(cancel);
            PointCloud& pc = clouds[static_cast<std::size_t>(t - lo)];
            pc.field_names = campaign_cloud_fields();
            recs[static_cast<std::size_t>(t - lo)] = run_one(c, t, &pc);
            progress.add();
          }
        });
      });
      for (const auto& pc : clouds) append(cloud, pc);
      if (!blocks.empty()) {
        const fs::path seal = blocks / block_name(b, ".sum");
        std::error_code ec;
        fs::remove(seal, ec);  // unsealed while its files change (a regular file: checked above)
        write_cloud_csv(blocks / block_name(b, ".cloud.csv"), cloud);
        const std::string records = records_csv(c, recs);
        write_file_atomic(blocks / block_name(b, ".csv"), records);
        std::string cloud_bytes;
        if (c.cloud_stride > 0) cloud_bytes = read_input_file(blocks / block_name(b, ".cloud.csv"));
        write_file_atomic(seal, block_seal(c, hash, b, records, c.cloud_stride > 0 ? &cloud_bytes : nullptr));
      }
      ++res.computed_blocks;
    } else {
      const fs::path f = blocks / block_name(b, ".csv");
      recs = parse_records_csv(c, read_input_file(f), f.string());
      if (static_cast<long>(recs.size()) != hi - lo)
        throw Error(f.string() + ": " + std::to_string(recs.size()) + " records, expected " + std::to_string(hi - lo) +
                    " (delete it to recompute the block)");
      for (long t = lo; t < hi; ++t) {  // the tasks of this block, in order (a seal covers bytes, not meaning)
        const RunRecord& r = recs[static_cast<std::size_t>(t - lo)];
        if (r.controller != static_cast<int>(t / c.count) || r.run != t % c.count)
          throw Error(f.string() + ": record " + std::to_string(t - lo + 1) + " is run " + std::to_string(r.run) +
                      " of controller " + std::to_string(r.controller) + ", expected run " + std::to_string(t % c.count) +
                      " of controller " + std::to_string(t / c.count) + " (delete it to recompute the block)");
      }
      if (c.cloud_stride > 0) cloud = read_block_cloud(blocks / block_name(b, ".cloud.csv"));
      ++res.reused_blocks;
    }
    for (const auto& r : recs) res.total_steps += r.steps;
    res.records.insert(res.records.end(), recs.begin(), recs.end());
    append(res.cloud, cloud);
  }
  progress.finish();
  res.missing_blocks = 0;
  if (o.shards > 1 && !blocks.empty())
    for (long b = 0; b < nb; ++b)
      if (!fs::exists(blocks / block_name(b, ".sum"))) ++res.missing_blocks;
  res.complete = o.shards == 1 || (!blocks.empty() && res.missing_blocks == 0);
  return res;
}

}  // namespace vsing::validate
