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


std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string block_name(long b, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "block_%06ld%s", b, ext);
  return buf;
}
}  // namespace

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
  r.start_distance = c.cylinder.signed_distance(start.w_c);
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
  r.crossings = s.crossings;
  r.min_abs_distance = s.min_abs_distance;
  r.min_sigma_min = s.min_sigma_min;
  r.peak_v_classical = s.peak_v_classical;
  r.peak_v = s.peak_v;
  r.fov_exits = s.fov_exits;
  r.steps = s.steps;
  r.nonfinite = s.nonfinite;
  if (cloud && c.cloud_stride > 0) {
    for (const auto& step : res.trajectory.steps) {
      const double v[5] = {static_cast<double>(r.run), static_cast<double>(r.controller), step.t, step.sigma_min,
                           step.cyl_distance};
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
  if (!o.state_dir.empty()) {
    blocks = o.state_dir / "blocks";
    ensure_writable_subdir(blocks);  // a link there would put the blocks, and leave them, elsewhere
    char hex[32];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(campaign_fingerprint(c))));
    const fs::path fp = blocks / "fingerprint.txt";
    const std::string want = std::string(hex) + " runs=" + std::to_string(c.runs()) + " block_size=" +
                             std::to_string(c.block_size) + "\n";
    if (fs::exists(fp)) {
      const std::string have = read_input_file(fp, 4096);  // a FIFO or a huge file here is not a fingerprint
      if (have != want)
        throw Error(blocks.string() + " holds blocks of another campaign (fingerprint " + have.substr(0, 16) +
                    ", this campaign " + hex + "): use a fresh output directory");
    } else {
      write_file_atomic(fp, want);
    }
  }
  std::vector<long> mine;
  for (long b = 0; b < nb; ++b)
    if (b % o.shards == o.shard) mine.push_back(b);
  // Which blocks are done already (the records file is written last: its presence marks a complete block).
  std::vector<long> todo;
  for (long b : mine) {
    const bool have = !blocks.empty() && fs::exists(blocks / block_name(b, ".csv"));
    if (!have) todo.push_back(b);
  }
  if (!o.compute && !todo.empty()) {
    std::string list;
    for (std::size_t i = 0; i < todo.size() && i < 8; ++i) list += (i ? ", " : "") + block_name(todo[i], ".csv");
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
        write_cloud_csv(blocks / block_name(b, ".cloud.csv"), cloud);
        write_file_atomic(blocks / block_name(b, ".csv"), records_csv(c, recs));
      }
      ++res.computed_blocks;
    } else {
      const fs::path f = blocks / block_name(b, ".csv");
      recs = parse_records_csv(c, read_input_file(f), f.string());
      if (static_cast<long>(recs.size()) != hi - lo)
        throw Error(f.string() + ": " + std::to_string(recs.size()) + " records, expected " + std::to_string(hi - lo) +
                    " (delete it to recompute the block)");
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
      if (!fs::exists(blocks / block_name(b, ".csv"))) ++res.missing_blocks;
  res.complete = o.shards == 1 || (!blocks.empty() && res.missing_blocks == 0);
  return res;
}

}  // namespace vsing::validate
