// The reconstruction pipeline and its outputs.
#include "vsing/reconstruct/reconstruct.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"
#include "vsing/io/manifest.h"
#include "vsing/reconstruct/reconstruct_json.h"

namespace vsing::reconstruct {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

SingularSamples stride_subsample(const SingularSamples& s, std::size_t max_n) {
  if (s.size() <= max_n || max_n == 0) return s;
  SingularSamples o;
  o.method = s.method;
  const double stride = static_cast<double>(s.size()) / static_cast<double>(max_n);
  for (std::size_t k = 0; k < max_n; ++k) {
    const auto i = static_cast<std::size_t>(std::floor(k * stride));
    o.points.push_back(s.points[i]);
    if (!s.normals.empty()) o.normals.push_back(s.normals[i]);
  }
  return o;
}

Vec3 box_centre(const SweepBox& b) { return b.origin + b.w_R_b * (0.5 * b.extent()); }

}  // namespace

const CylinderFit* Reconstruction::best() const {
  if (polished.found) return &polished;
  if (pcl.found) return &pcl;
  if (cgal.found) return &cgal;
  return nullptr;
}

Reconstruction reconstruct_from_samples(SingularSamples samples, const SweepBox& box,
                                        const std::optional<Cylinder>& analytic, const ReconstructOptions& o) {
  const auto t0 = Clock::now();
  o.check();
  Reconstruction r;
  r.box = box;
  r.analytic = analytic;
  r.samples = std::move(samples);
  {  // drop non-finite samples (NaN normals are replaced by zero ones already)
    SingularSamples clean;
    clean.method = r.samples.method;
    clean.edges = r.samples.edges;
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      if (!r.samples.points[i].allFinite()) continue;
      clean.points.push_back(r.samples.points[i]);
      if (i < r.samples.normals.size()) clean.normals.push_back(r.samples.normals[i]);
    }
    r.samples = std::move(clean);
  }
  if (r.samples.normals.size() != r.samples.size()) r.samples.normals = estimate_normals_pcl(r.samples.points, 16);
  const double h = box.step.minCoeff();
  RansacOptions ro;
  ro.epsilon = o.epsilon_steps * h;
  ro.cluster_epsilon = o.cluster_steps * h;
  ro.seed = o.seed;
  ro.max_radius = box.extent().norm();
  const SingularSamples sub = stride_subsample(r.samples, o.max_ransac_samples);
  r.cgal.method = "cgal_efficient_ransac";
  r.cgal.note = "disabled";
  r.pcl.method = "pcl_sac_cylinder";
  r.pcl.note = "disabled";
  if (o.cgal) r.cgal = fit_cgal_ransac(sub, ro);
  if (o.pcl) r.pcl = fit_pcl_sac(sub, ro);
  // Guess for the polish: the RANSAC fit closer to the samples.
  const CylinderFit* guess = nullptr;
  for (const CylinderFit* f : {&r.pcl, &r.cgal})
    if (f->found && (!guess || rms_distance(sub.points, f->cylinder) < rms_distance(sub.points, guess->cylinder)))
      guess = f;
  r.polished.method = "nlopt_polish";
  if (guess) {
    PolishOptions po;
    po.inlier_threshold = o.polish_steps * h;
    r.polished = polish_cylinder(r.samples.points, guess->cylinder, po);
    r.polished.note = "started from " + guess->method;
  } else {
    r.polished.note = "no RANSAC fit to start from";
  }
  r.seconds_total = since(t0);
  return r;
}

Reconstruction reconstruct_from_points(const Points3& pts, const ReconstructOptions& o) {
  const auto t0 = Clock::now();
  o.check();
  const Cylinder analytic = singularity_cylinder(pts);  // GeometryError for degenerate input
  const SweepBox box = auto_box(pts, o.box);
  const GridField g = sample_signed_field(pts, box);
  const double t_sampling = since(t0);
  const auto t1 = Clock::now();
  const ScalarField exact = [&pts](const Vec3& c) { return signed_field(pts, c); };
  SingularSamples s = zero_crossings(g, &exact);
  const double t_samples = since(t1);
  Reconstruction r = reconstruct_from_samples(std::move(s), box, analytic, o);
  r.input = "points";
  r.object_points = pts;
  r.field = "g = det(L)·(Z1 Z2 Z3)³";
  r.seconds_sampling = t_sampling;
  r.seconds_samples = t_samples;
  r.seconds_total = since(t0);
  return r;
}

PointCloud read_sample_cloud(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".pcd") return read_pcd(file);
  if (ext == ".ply") return read_ply(file);
  if (ext != ".csv") throw InputError(file.string(), 0, "", "expected a .pcd, .ply or .csv sample file");
  const CsvTable t = CsvTable::read(file);
  int ix = t.find("x"), iy = t.find("y"), iz = t.find("z");
  if (ix < 0 || iy < 0 || iz < 0) {
    ix = t.find("cx");
    iy = t.find("cy");
    iz = t.find("cz");
  }
  if (ix < 0 || iy < 0 || iz < 0)
    throw InputError(file.string(), 1, "x", "expected columns x,y,z (or cx,cy,cz) of the camera centres");
  PointCloud c;
  std::vector<int> cols;
  for (std::size_t k = 0; k < t.header().size(); ++k) {
    const int ki = static_cast<int>(k);
    if (ki == ix || ki == iy || ki == iz) continue;
    // Keep numeric columns only (ids and names are skipped): decided on the first row.
    if (t.rows() == 0) continue;
    char* end = nullptr;
    const std::string& cell = t.cell(0, k);
    std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0') {
      if (cell != "nan" && cell != "inf" && cell != "-inf") continue;
    }
    c.field_names.push_back(t.header()[k]);
    cols.push_back(ki);
  }
  c.reserve(t.rows());
  std::vector<double> vals(cols.size());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Vec3 p(t.number(r, ix), t.number(r, iy), t.number(r, iz));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const std::string& cell = t.cell(r, static_cast<std::size_t>(cols[k]));
      vals[k] = cell == "nan" ? std::nan("") : t.number(r, cols[k]);
    }
    c.add(p, vals.data());
  }
  return c;
}

namespace {
const std::vector<std::string>& signed_names() {
  static const std::vector<std::string> n = {"g", "signed_field", "det_signed", "det_identity", "det_L"};
  return n;
}
const std::vector<std::string>& sigma_names() {
  static const std::vector<std::string> n = {"sigma_min", "sigma_6", "sigma6"};
  return n;
}

/// Field names of a sample file, from its header only.
std::vector<std::string> header_fields(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::vector<std::string> names;
  std::string line;
  const std::string ext = f.extension().string();
  if (ext == ".csv") {
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') return split_csv_line(line);
    return names;
  }
  for (int k = 0; k < 200 && std::getline(in, line); ++k) {
    std::istringstream ss(line);
    std::string w;
    ss >> w;
    if (ext == ".pcd" && w == "FIELDS") {
      while (ss >> w) names.push_back(w);
      return names;
    }
    if (ext == ".ply" && w == "property") {
      std::string type, name;
      ss >> type >> name;
      names.push_back(name.rfind("scalar_", 0) == 0 ? name.substr(7) : name);
    }
    if (w == "end_header" || w == "DATA") break;
  }
  return names;
}
}  // namespace

namespace {
/// A scattered cloud's box: its bounding box, with the mean sample spacing as the "step".
SweepBox bounding_box(const PointCloud& cloud) {
  SweepBox box;
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 p(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  box.origin = lo;
  const Vec3 size = (hi - lo).cwiseMax(1e-300);
  const double spacing = std::cbrt(size.prod() / static_cast<double>(std::max<std::size_t>(1, cloud.size())));
  for (int k = 0; k < 3; ++k) {
    box.n[k] = std::max(2, static_cast<int>(std::round(size[k] / spacing)) + 1);
    box.step[k] = size[k] / (box.n[k] - 1);
  }
  return box;
}
}  // namespace

std::filesystem::path find_map_samples(const std::filesystem::path& p, const std::string& field) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(p)) return p;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(p))
    if (e.is_regular_file()) files.push_back(e.path());
  auto rank = [](const fs::path& f) {
    const std::string x = f.extension().string();
    return x == ".pcd" ? 0 : x == ".ply" ? 1 : x == ".csv" ? 2 : 3;
  };
  std::sort(files.begin(), files.end(), [&](const fs::path& a, const fs::path& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.filename() < b.filename();
  });
  for (const auto* names : {&signed_names(), &sigma_names()})
    for (const fs::path& f : files) {
      if (rank(f) == 3) continue;
      const auto h = header_fields(f);
      auto has = [&](const std::string& n) { return std::find(h.begin(), h.end(), n) != h.end(); };
      if (!field.empty()) {
        if (has(field)) return f;
        continue;
      }
      for (const auto& n : *names)
        if (has(n)) return f;
    }
  throw InputError(p.string(), 0, field,
                   "no .pcd/.ply/.csv sample file in this directory has " +
                       (field.empty() ? std::string("a signed field (g, signed_field, det_signed, det_identity, det_L) or sigma_min")
                                      : "the field '" + field + "'"));
}

Reconstruction reconstruct_from_cloud(const PointCloud& cloud, const std::string& source,
                                      const std::optional<Points3>& pts, const ReconstructOptions& o) {
  const auto t0 = Clock::now();
  o.check();
  const auto& signed_names_ = signed_names();
  const auto& sigma_names_ = sigma_names();
  int field = -1;
  bool is_signed = false;
  std::string name;
  if (!o.field.empty()) {
    field = cloud.field_index(o.field);
    if (field < 0) {
      std::string have;
      for (const auto& f : cloud.field_names) have += (have.empty() ? "" : ", ") + f;
      throw InputError(source, 0, o.field, "no such field in the samples (fields: " + have + ")");
    }
    name = o.field;
    is_signed = std::find(sigma_names_.begin(), sigma_names_.end(), o.field) == sigma_names_.end();
  } else {
    for (const auto& n : signed_names_)
      if (field < 0 && (field = cloud.field_index(n)) >= 0) name = n, is_signed = true;
    for (const auto& n : sigma_names_)
      if (field < 0 && (field = cloud.field_index(n)) >= 0) name = n;
    if (field < 0) {
      std::string have;
      for (const auto& f : cloud.field_names) have += (have.empty() ? "" : ", ") + f;
      throw InputError(source, 0, "",
                       "the samples have neither a signed field (g, signed_field, det_signed, det_identity, "
                       "det_L) nor sigma_min; fields: " + (have.empty() ? std::string("none") : have) +
                           " (choose one with --field)");
    }
  }
  std::optional<Cylinder> analytic;
  if (pts && pts->size() == 3) analytic = singularity_cylinder(*pts);
  SingularSamples s;
  SweepBox box;
  bool grid_ok = true;
  GridField g;
  try {
    g = grid_from_cloud(cloud, field, source);
    box = g.box;
  } catch (const InputError&) {
    grid_ok = false;  // scattered samples (or a grid in another frame)
  }
  const double t_read = since(t0);
  const auto t1 = Clock::now();
  if (is_signed && !grid_ok) {
    Points3 p;
    std::vector<double> v;
    p.reserve(cloud.size());
    v.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      p.emplace_back(cloud.xyz[3 * i], cloud.xyz[3 * i + 1], cloud.xyz[3 * i + 2]);
      v.push_back(cloud.field(i, static_cast<std::size_t>(field)));
    }
    if (analytic) {
      const Points3 p3 = *pts;
      const ScalarField exact = [p3](const Vec3& c) { return signed_field(p3, c); };
      s = scattered_crossings(p, v, &exact);
    } else {
      s = scattered_crossings(p, v, nullptr);
    }
    box = bounding_box(cloud);
  } else if (is_signed) {
    if (analytic) {
      const Points3 p3 = *pts;
      const ScalarField exact = [p3](const Vec3& c) { return signed_field(p3, c); };
      s = zero_crossings(g, &exact);
    } else {
      s = zero_crossings(g, nullptr);
    }
  } else if (grid_ok) {
    s = sigma_min_valleys(g, o.valley_zero_tol);
  } else {
    std::vector<double> v;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double x = cloud.field(i, static_cast<std::size_t>(field));
      if (std::isfinite(x)) v.push_back(x);
    }
    if (v.empty()) throw InputError(source, 0, name, "no finite value");
    double thr = o.sigma_threshold;
    if (!(thr > 0)) {
      const std::size_t q = std::min(v.size() - 1, v.size() / 50);
      std::nth_element(v.begin(), v.begin() + static_cast<long>(q), v.end());
      thr = v[q];
    }
    s = sigma_min_threshold(cloud, field, thr);
    box = bounding_box(cloud);
  }
  const double t_samples = since(t1);
  Reconstruction r = reconstruct_from_samples(std::move(s), box, analytic, o);
  r.box_known = grid_ok;
  if (pts) r.object_points = *pts;
  r.input = source;
  r.field = name;
  r.seconds_sampling = t_read;
  r.seconds_samples = t_samples;
  r.seconds_total = since(t0);
  return r;
}

Vec3 Reconstruction::comparison_point() const { return box_centre(box); }

double Reconstruction::inlier_threshold() const { return 0.25 * box.step.minCoeff(); }

std::optional<CylinderComparison> Reconstruction::best_vs_analytic() const {
  const CylinderFit* b = best();
  if (!b || !analytic) return std::nullopt;
  return compare_cylinders(b->cylinder, *analytic, comparison_point());
}

std::vector<OutputFile> write_reconstruction(const Reconstruction& r, const std::filesystem::path& dir) {
  std::vector<OutputFile> out;
  const CylinderFit* b = r.best();
  PointCloud c;
  c.field_names = {"nx", "ny", "nz", "dist_fitted", "dist_analytic"};
  c.reserve(r.samples.size());
  const double nan = std::nan("");
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const Vec3& p = r.samples.points[i];
    const Vec3 n = i < r.samples.normals.size() ? r.samples.normals[i] : Vec3::Zero();
    const double v[5] = {n.x(), n.y(), n.z(), b ? b->cylinder.signed_distance(p) : nan,
                         r.analytic ? r.analytic->signed_distance(p) : nan};
    c.add(p, v);
  }
  write_pcd(dir / "samples.pcd", c);
  write_ply(dir / "samples.ply", c);
  write_cloud_csv(dir / "samples.csv", c);
  out.push_back({"samples.pcd", "pcd", "singular samples with normals and signed distances to the fitted and analytic cylinders"});
  out.push_back({"samples.ply", "ply", "the same samples as PLY (scalar_ properties)"});
  out.push_back({"samples.csv", "csv", "the same samples as CSV"});
  if (b) {
    const TriangleMesh m = cylinder_mesh_in_box(b->cylinder, r.box);
    write_mesh_ply_off(m, dir / "cylinder_mesh.ply", dir / "cylinder_mesh.off");
    out.push_back({"cylinder_mesh.ply", "ply", "triangle mesh of the fitted cylinder clipped to the swept box"});
    out.push_back({"cylinder_mesh.off", "off", "the same mesh as OFF"});
  }
  write_json_atomic(dir / "report.json", to_json(r));
  out.push_back({"report.json", "json", "fits (CGAL, PCL, polished), their agreement and the comparison with the analytic cylinder"});
  return out;
}

}  // namespace vsing::reconstruct
