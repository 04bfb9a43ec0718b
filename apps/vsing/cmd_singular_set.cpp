// `vsing singular-set`: every real singular camera centre of n object points, exact and certified
// (singular/singular_set.h); or, with --random N, a study over random four-point objects.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "command.h"
#include "vsing/core/format_number.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/pose_csv.h"
#include "vsing/reconstruct/reconstruct_json.h"
#include "vsing/singular/singular_set.h"
#include "vsing/singular/singular_set_json.h"

namespace vsing::app {
namespace {

namespace rec = vsing::reconstruct;
namespace sing = vsing::singular;

struct SingularSetOptions {
  std::string points, scenario, out, distribution = "uniform";
  int random = 0;
  long long seed = 1;
  double near_tau = 1e-5;  ///< 0: no near-singular search
  int threads = 0;
  nlohmann::json options;
};

std::string ply_of(const sing::SingularSet& s) {
  std::ostringstream o;
  o.precision(9);
  o << "ply\nformat ascii 1.0\ncomment vsing singular-set: real singular camera centres\nelement vertex "
    << s.centres.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nproperty float scalar_sigma_min\n"
       "property float scalar_admissible\nend_header\n";
  for (const sing::SingularCentre& c : s.centres)
    o << c.position.x() << ' ' << c.position.y() << ' ' << c.position.z() << ' '
      << (std::isfinite(c.sigma_min) ? c.sigma_min : -1.0) << ' ' << (c.admissible ? 1 : 0) << '\n';
  return o.str();
}

void run_one(const SingularSetOptions& o) {
  Points3 pts;
  std::string src;
  if (!o.points.empty()) {
    protect_input(o.points);
    pts = read_points_csv(o.points);
    validate_points(pts, o.points, 0, "points");
    src = o.points;
  } else {
    protect_input(o.scenario);
    const auto file = resolve_scenario(o.scenario);
    protect_input(file);
    pts = load_scenario(file).points;
    src = o.scenario;
  }
  if (pts.size() < 3)
    throw InputError(src, 0, "points", "need at least three points, got " + std::to_string(pts.size()));
  std::optional<Intrinsics> camera;
  if (o.points.empty()) camera = load_scenario(resolve_scenario(o.scenario)).camera;
  const std::filesystem::path dir(o.out);
  check_output_dir(dir);
  const auto t0 = std::chrono::steady_clock::now();
  sing::SingularSet s;
  std::optional<sing::NearSingularSet> near;
  try {
    s = sing::singular_set(pts);
    if (pts.size() >= 4 && o.near_tau > 0) {
      sing::NearSingularOptions no;
      no.tau = o.near_tau;
      near = sing::near_singular_set(pts, no);
    }
  } catch (const GeometryError& e) {
    throw InputError(src, 0, "points", std::string(e.what()) + "; expected no repeated points and no collinear triple");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // One writer per directory (a second run waits for none: it is refused), the previous run's outputs retired
  // (a study's objects.csv / study.json do not stay beside a points run's centres, and the reverse).
  const auto claim = claim_output_dir(dir, "singular-set");
  Manifest manifest("singular-set");
  write_file_atomic(dir / "centres.csv", sing::centres_csv(s));
  manifest.add_output("centres.csv", "csv", "real singular camera centres: position, sigma_min, admissible, mirror, pair");
  write_file_atomic(dir / "centres.ply", ply_of(s));
  manifest.add_output("centres.ply", "ply", "the centres as a point cloud (scalar_sigma_min, scalar_admissible)");
  nlohmann::json j = sing::to_json(s, camera);
  if (near) j["near"] = sing::to_json(*near, camera);
  write_json_atomic(dir / "singular_set.json", j);
  manifest.add_output("singular_set.json", "json", "the singular set: kind, certificate, counts, centres");
  manifest.set_timing("singular_set", secs);
  manifest.json()["options"] = o.options;
  manifest.write(dir / "manifest.json");
  std::cout << "vsing singular-set: " << pts.size() << " points, ";
  if (s.locus.kind == SingularLocus::Kind::Cylinder) {
    std::cout << "the cylinder (radius " << s.locus.cylinder.radius << ")";
  } else {
    int adm = 0;
    for (const auto& c : s.centres) adm += c.admissible;
    std::cout << s.centres.size() << " real singular centre(s), " << adm << " admissible";
    const auto& vis = j["visibility"];
    std::cout << " (" << vis["within_30deg"].get<int>() << " within a 30 deg cone, " << vis["within_60deg"].get<int>()
              << " within 60 deg";
    if (camera) std::cout << ", " << vis["camera_sees_all"].get<int>() << " seen whole by the scenario's camera";
    std::cout << ")";
  }
  if (near)
    std::cout << "; near-singular (sigma ratio < " << o.near_tau << "): " << near->centres.size() << " centre(s)"
              << (near->centres.empty() ? "" : ", smallest ratio " + format_number(near->centres.front().sigma_ratio));
  std::cout << "; " << s.certificate << "\nresults in " << std::filesystem::absolute(dir).lexically_normal().string()
            << "\n";
}

void run_study(const SingularSetOptions& o) {
  const std::filesystem::path dir(o.out);
  check_output_dir(dir);
  ThreadLimit limit(o.threads);
  const sing::SingularSetStudy st = sing::singular_set_study(o.random, static_cast<std::uint64_t>(o.seed), o.distribution);
  std::vector<double> t, cpu;
  for (const auto& r : st.rows) t.push_back(r.seconds), cpu.push_back(r.cpu_seconds);
  std::sort(t.begin(), t.end());
  std::sort(cpu.begin(), cpu.end());
  auto q = [&](double f) { return t.empty() ? 0.0 : t[std::min(t.size() - 1, static_cast<std::size_t>(f * static_cast<double>(t.size())))]; };
  // One writer per directory (a second run waits for none: it is refused), the previous run's outputs retired
  // (a study's objects.csv / study.json do not stay beside a points run's centres, and the reverse).
  const auto claim = claim_output_dir(dir, "singular-set");
  Manifest manifest("singular-set");
  std::ostringstream csv;
  csv.precision(17);
  csv << "object,centres,admissible,certified,largest_sigma_min,largest_sigma_ratio,within_30deg,within_60deg\n";
  for (std::size_t i = 0; i < st.rows.size(); ++i) {
    const auto& r = st.rows[i];
    csv << i << ',' << r.centres << ',' << r.admissible << ',' << (r.certified ? 1 : 0) << ',' << r.largest_sigma_min << ','
        << r.largest_sigma_ratio << ',' << r.within_30deg << ',' << r.within_60deg << '\n';
  }
  write_file_atomic(dir / "objects.csv", csv.str());
  manifest.add_output("objects.csv", "csv", "per random object: centre count, admissible count, certified, largest sigma_min (centres -1: degenerate draw)");
  nlohmann::json j;
  j["objects"] = o.random;
  j["seed"] = o.seed;
  j["distribution"] = o.distribution;
  nlohmann::json h = nlohmann::json::object(), ha = nlohmann::json::object();
  for (const auto& [k, v] : st.centres_histogram) h[std::to_string(k)] = v;
  for (const auto& [k, v] : st.admissible_histogram) ha[std::to_string(k)] = v;
  j["centres_histogram"] = h;
  j["admissible_histogram"] = ha;
  j["certified"] = st.certified;
  // Visibility: the cone half-angle a camera at each admissible centre needs to see every point.
  std::vector<double> cone = st.cone_half_angles_deg;
  std::sort(cone.begin(), cone.end());
  auto cq = [&](double f) { return cone.empty() ? 0.0 : cone[std::min(cone.size() - 1, static_cast<std::size_t>(f * static_cast<double>(cone.size())))]; };
  const auto above = [&](double deg) {
    return cone.empty() ? 0.0 : static_cast<double>(cone.end() - std::upper_bound(cone.begin(), cone.end(), deg)) / static_cast<double>(cone.size());
  };
  j["cone_half_angle_deg"] = {{"admissible_centres", cone.size()}, {"median", cq(0.5)}, {"p90", cq(0.9)},
                              {"share_above_30deg", above(30)}, {"share_above_60deg", above(60)}};
  j["largest_sigma_min"] = st.largest_sigma_min;
  j["largest_sigma_ratio"] = st.largest_sigma_ratio;
  write_json_atomic(dir / "study.json", j);
  manifest.add_output("study.json", "json", "histograms of centre counts and admissible counts (deterministic for a seed)");
  double sum = 0;
  for (double x : t) sum += x;
  manifest.json()["per_object_seconds"] = {{"median", q(0.5)}, {"p99", q(0.99)}, {"max", t.empty() ? 0.0 : t.back()},
                                           {"mean", t.empty() ? 0.0 : sum / static_cast<double>(t.size())}};
  double csum = 0;
  for (double x : cpu) csum += x;
  manifest.json()["per_object_cpu_seconds"] = {
      {"median", cpu.empty() ? 0.0 : cpu[cpu.size() / 2]},
      {"max", cpu.empty() ? 0.0 : cpu.back()},
      {"mean", cpu.empty() ? 0.0 : csum / static_cast<double>(cpu.size())}};
  manifest.set_timing("study", st.wall_seconds);
  manifest.json()["options"] = o.options;
  manifest.write(dir / "manifest.json");
  std::cout << "vsing singular-set: " << o.random << " random objects (" << o.distribution << ", seed " << o.seed
            << "): centres " << h.dump() << ", admissible " << ha.dump() << ", " << st.certified
            << " certified; admissible centres need a cone of median " << format_number(cq(0.5)) << " deg, "
            << format_number(100 * above(30)) << " % above 30 deg, " << format_number(100 * above(60)) << " % above 60 deg; largest sigma_min " << st.largest_sigma_min << " (sigma_min/sigma_max "
            << st.largest_sigma_ratio << "), median " << q(0.5) * 1e3 << " ms wall, "
            << (cpu.empty() ? 0.0 : cpu[cpu.size() / 2]) * 1e3 << " ms CPU per object, " << st.wall_seconds << " s wall\nresults in "
            << std::filesystem::absolute(dir).lexically_normal().string() << "\n";
}

void run_singular_set(const SingularSetOptions& o) {
  const int given = !o.points.empty() + !o.scenario.empty() + (o.random > 0);
  if (given != 1)
    throw InputError("command line", 0, "--points", "expected exactly one of SCENARIO, --points P.csv, --random N");
  if (o.random > 0) {
    run_study(o);
  } else {
    run_one(o);
  }
}

CommandRegistrar reg(35, [](CLI::App& root) {
  auto o = std::make_shared<SingularSetOptions>();
  auto* sub = root.add_subcommand("singular-set", "every real singular camera centre of n points, exact and certified (no search box)");
  sub->add_option("--points", o->points, "object points CSV (X,Y,Z)");
  sub->add_option("scenario", o->scenario, "a scenario YAML or a bundled scenario's NAME (`vsing scenarios`): its object points (or --points)");
  sub->add_option("--near-tau", o->near_tau,
                  "n >= 4: also report local minima of sigma_min/sigma_max below this (0: skip; docs/design.md)")
      ->check(CLI::Range(0.0, 0.999999));
  sub->add_option("--random", o->random, "a study over N random four-point objects instead")->check(integer_in(1, 100000000));
  sub->add_option("--seed", o->seed, "seed of --random")->check(integer_in(0, 4294967295LL));
  sub->add_option("--distribution", o->distribution, "vertices of --random: uniform in [-1,1]^3 or normal")
      ->check(one_of({"uniform", "normal"}));
  sub->add_option("-o,--output", o->out, "output DIRECTORY")->required();
  add_threads_option(sub, o->threads);
  sub->callback([o, sub] {
    o->options = options_json(*sub);
    run_singular_set(*o);
  });
});

}  // namespace
}  // namespace vsing::app
