// Per-sample fields of a map.
#include "vsing/map/sample.h"

#include <cmath>
#include <limits>

#include "vsing/core/format_number.h"
#include "vsing/core/interaction.h"
#include "vsing/core/metrics.h"

namespace vsing::map {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Slots of a direct row that are not in the record.
constexpr int kSlotU = -1, kSlotV = -2;

// Orientation-dependent names aggregated by a cone policy, and where they sit in the per-orientation layout.
const char* const kConeMetrics[] = {"sigma_min", "sigma_max", "cond", "trace_F", "det_F", "logdet_F",
                                    "lambda_min_F", "lambda_max_F", "sigma_ratio"};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double unit_double(std::uint64_t& state) {  // [0, 1)
  state = splitmix64(state);
  return static_cast<double>(state >> 11) * 0x1.0p-53;
}

// Per-orientation layout (one slot per name), shared by every policy.
struct Layout {
  int n = 3;
  bool cyl = true, fov = false;
  int q, xy, Z, sigma, rank, cond, det_L, sign, det_id, trace, detF, logdet, lmin, lmax, cyld, singular, in_fov,
      valid, ratio, size;
  Layout(int n_, bool cyl_, bool fov_) : n(n_), cyl(cyl_), fov(fov_) {
    int k = 0;
    q = k, k += 4;
    xy = k, k += 2 * n;
    Z = k, k += n;
    sigma = k, k += 6;
    rank = k++, cond = k++, det_L = k++, sign = k++, det_id = k++, trace = k++, detF = k++, logdet = k++;
    lmin = k++, lmax = k++;
    cyld = k++, singular = k++, in_fov = k++, valid = k++, ratio = k++;
    size = k;
  }
};
}  // namespace

const char* distance_field(int n) { return n == 3 ? "cyl_distance" : "singular_distance"; }

std::vector<std::string> available_fields(const PositionGrid& grid, const OrientationPolicy& o, bool with_fov, int n,
                                          bool cyl) {
  std::vector<std::string> f;
  if (grid.planar()) f = {"u", "v"};
  if (o.kind == OrientationKind::Cone) {
    f.insert(f.end(), {"det_identity", "sign_det_L"});
    if (cyl) f.push_back(distance_field(n));
    for (const char* m : kConeMetrics)
      for (const char* a : {"_min", "_max", "_mean"}) f.push_back(std::string(m) + a);
    f.insert(f.end(), {"rank_min", "rank_max", "n_valid", "singular", "valid"});
    return f;
  }
  f.insert(f.end(), {"qw", "qx", "qy", "qz"});
  for (int i = 1; i <= n; ++i) {
    f.push_back("x" + std::to_string(i));
    f.push_back("y" + std::to_string(i));
  }
  for (int i = 1; i <= n; ++i) f.push_back("Z" + std::to_string(i));
  // The singular values of L, descending: the largest and the smallest under the names every other output
  // gives them (the cone's sigma_min_min, the servo's sigma_min, ...); sigma_1 and sigma_6 are their aliases.
  f.insert(f.end(), {"sigma_max", "sigma_2", "sigma_3", "sigma_4", "sigma_5", "sigma_min"});
  f.insert(f.end(), {"rank", "cond", "det_L", "sign_det_L", "det_identity", "trace_F", "det_F", "logdet_F",
                     "lambda_min_F", "lambda_max_F"});
  if (cyl) f.push_back(distance_field(n));
  f.push_back("singular");
  if (with_fov) f.push_back("in_fov");
  f.push_back("valid");
  return f;
}

SampleEvaluator::SampleEvaluator(const MapSpec& spec, const EvalContext& ctx, const std::optional<Intrinsics>& camera)
    : spec_(spec), ctx_(ctx), camera_(camera), n_points_(static_cast<int>(ctx.points.size())) {
  all_ = available_fields(spec.grid, spec.orientation, spec.fov, n_points_, true);
  for (const auto& name : spec.fields) {
    int idx = -1;
    for (std::size_t i = 0; i < all_.size(); ++i)
      if (all_[i] == name) idx = static_cast<int>(i);
    if (idx < 0) throw Error("map '" + spec.name + "': field '" + name + "' is not available");
    selected_.push_back(idx);
    // What nothing reads is not computed: the quaternion (a cone reports none) and the distance to the
    // cylinder.
    if (spec.orientation.kind != OrientationKind::Cone && (name == "qw" || name == "qx" || name == "qy" || name == "qz"))
      need_quaternion_ = true;
    if (name.rfind(distance_field(n_points_), 0) == 0) need_cylinder_ = true;
  }
  // Without a cone, each field is one slot of the orientation's record (or u, v): the rows are read from
  // the records directly, in the order of available_fields().
  if (spec.orientation.kind != OrientationKind::Cone) {
    const Layout L(n_points_, true, spec.fov);
    std::vector<int> slot;
    if (spec.grid.planar()) slot = {kSlotU, kSlotV};
    for (int i = 0; i < 4; ++i) slot.push_back(L.q + i);
    for (int i = 0; i < 3 * n_points_; ++i) slot.push_back(L.xy + i);  // xy then Z: contiguous
    for (int i = 0; i < 6; ++i) slot.push_back(L.sigma + i);
    for (int j : {L.rank, L.cond, L.det_L, L.sign, L.det_id, L.trace, L.detF, L.logdet, L.lmin, L.lmax}) slot.push_back(j);
    if (L.cyl) slot.push_back(L.cyld);
    slot.push_back(L.singular);
    if (L.fov) slot.push_back(L.in_fov);
    slot.push_back(L.valid);
    if (slot.size() != all_.size()) throw std::logic_error("sample layout and available_fields() disagree");
    for (int idx : selected_) {
      direct_.push_back(slot[static_cast<std::size_t>(idx)]);
      need_uv_ = need_uv_ || direct_.back() < 0;
    }
  }
}

Pose SampleEvaluator::orientation_at(std::uint64_t index, int k, const Vec3& w_c) const {
  const OrientationPolicy& o = spec_.orientation;
  auto target_check = [&](const Vec3& t) {
    if (!((t - w_c).norm() > 1e-12))
      throw GeometryError("map '" + spec_.name + "': sample " + format_number(index) + " at (" + format_number(w_c.x()) +
                          ", " + format_number(w_c.y()) + ", " + format_number(w_c.z()) +
                          ") coincides with the look-at target: its orientation is undefined");
  };
  switch (o.kind) {
    case OrientationKind::Fixed: return Pose(o.w_R_c, w_c);
    case OrientationKind::File: return spec_.grid.list[index];
    case OrientationKind::LookAt: target_check(o.target); return look_at(w_c, o.target, o.roll);
    case OrientationKind::Cone: {
      target_check(o.target);
      const Vec3 d0 = (o.target - w_c).normalized();
      const Vec3 p = (std::abs(d0.x()) < 0.9 ? d0.cross(Vec3::UnitX()) : d0.cross(Vec3::UnitY())).normalized();
      const Vec3 q = d0.cross(p);
      // A stream per (sample, k): the same orientations whatever the chunking or the thread count.
      std::uint64_t st = splitmix64(o.seed ^ splitmix64(index * static_cast<std::uint64_t>(o.count) + static_cast<std::uint64_t>(k)));
      const double ct = 1.0 - unit_double(st) * (1.0 - std::cos(o.half_angle));
      const double phi = 2.0 * M_PI * unit_double(st);
      const double s = std::sqrt(std::max(0.0, 1.0 - ct * ct));
      const Vec3 d = ct * d0 + s * (std::cos(phi) * p + std::sin(phi) * q);
      return look_at(w_c, w_c + d, o.roll);
    }
  }
  return Pose();
}

void SampleEvaluator::pose_fields(const Pose& w_T_c, double* v) const {
  const Layout L(n_points_, true, spec_.fov);
  for (int k = 0; k < 4; ++k) v[L.q + k] = kNaN;
  if (need_quaternion_) {
    const auto qq = w_T_c.quaternion();
    v[L.q] = qq.w(), v[L.q + 1] = qq.x(), v[L.q + 2] = qq.y(), v[L.q + 3] = qq.z();
  }
  // The singular set's distance (signed for the cylinder); NaN without one (+inf is no distance to write).
  v[L.cyld] = need_cylinder_ && !ctx_.singular.empty() ? ctx_.singular.distance(w_T_c.w_c) : kNaN;
  for (int k = L.xy; k < L.cyld; ++k) v[k] = kNaN;
  v[L.singular] = 0, v[L.in_fov] = 0, v[L.valid] = 0, v[L.ratio] = kNaN;
}

bool SampleEvaluator::geometry(const Pose& w_T_c, double* v, Mat6& Lm) const {
  const Layout L(n_points_, true, spec_.fov);
  pose_fields(w_T_c, v);
  bool in_fov = true;
  for (int i = 0; i < 3; ++i) {
    const Vec3 c_p = w_T_c.to_camera(ctx_.points[i]);
    if (!(c_p.z() > ctx_.z_min)) return false;
    const double x = c_p.x() / c_p.z(), y = c_p.y() / c_p.z();
    v[L.xy + 2 * i] = x, v[L.xy + 2 * i + 1] = y, v[L.Z + i] = c_p.z();
    if (camera_ && !camera_->contains(x, y)) in_fov = false;
    Lm.middleRows<2>(2 * i) = interaction_point(x, y, c_p.z());
  }
  v[L.in_fov] = in_fov ? 1.0 : 0.0;
  return true;
}

void SampleEvaluator::store_metrics(const Metrics& m, double* v) const {
  const Layout L(n_points_, true, spec_.fov);
  if (n_points_ == 3) {
    double zprod = 1.0;
    for (int i = 0; i < 3; ++i) zprod *= v[L.Z + i];
    v[L.det_id] = m.det_L * zprod * zprod * zprod;
    v[L.sign] = m.det_L > 0 ? 1.0 : (m.det_L < 0 ? -1.0 : 0.0);
  }
  for (int i = 0; i < 6; ++i) v[L.sigma + i] = m.sigma[i];
  v[L.rank] = m.rank, v[L.cond] = m.cond, v[L.det_L] = m.det_L, v[L.trace] = m.trace_F, v[L.detF] = m.det_F;
  v[L.logdet] = m.logdet_F, v[L.lmin] = m.lambda_min_F, v[L.lmax] = m.lambda_max_F;
  v[L.ratio] = m.sigma_max() > 0 ? m.sigma_min() / m.sigma_max() : 0.0;
  v[L.singular] = v[L.ratio] < spec_.singular_threshold ? 1.0 : 0.0;
  // Finite input can still overflow (a camera 1e150 away): NaN singular values are no answer.
  const bool finite = m.sigma.allFinite() && std::isfinite(m.trace_F);
  v[L.valid] = finite && (!spec_.fov || v[L.in_fov] != 0) ? 1.0 : 0.0;
}

void SampleEvaluator::eval_orientations(const Pose* poses, std::size_t count, double* records) const {
  const Layout L(n_points_, true, spec_.fov);
  const std::size_t rs = static_cast<std::size_t>(L.size);
  if (n_points_ != 3) {
    for (std::size_t r = 0; r < count; ++r) {
      double* v = records + r * rs;
      pose_fields(poses[r], v);
      const PoseEvaluation ev = evaluate_pose(poses[r], ctx_);
      if (!ev.valid) continue;
      bool in_fov = true;
      for (int i = 0; i < n_points_; ++i) {
        v[L.xy + 2 * i] = ev.features.xy[2 * i], v[L.xy + 2 * i + 1] = ev.features.xy[2 * i + 1];
        v[L.Z + i] = ev.features.Z[i];
        if (camera_ && !camera_->contains(ev.features.xy[2 * i], ev.features.xy[2 * i + 1])) in_fov = false;
      }
      v[L.in_fov] = in_fov ? 1.0 : 0.0;
      store_metrics(ev.metrics, v);
    }
    return;
  }
  // Three points: the orientations whose points are all in front go through the batched metrics, kLanes6 at a
  // time; unused lanes repeat the first matrix of the batch (any finite matrix would do).
  Batch6 batch;
  Metrics m[kLanes6];
  double* pending[kLanes6];
  int lanes = 0;
  Mat6 Lm;
  auto flush = [&] {
    if (lanes == 1) {  // one matrix: the one-matrix kernel (the same bytes, a sixteenth of the work)
      Mat6 L0;  // from the batch: Lm may hold rows of a later pose that had a point behind the camera
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) L0(i, j) = batch.a[i][j][0];
      store_metrics(compute_metrics3(L0, ctx_.s.head<6>(), ctx_.rank_rtol), pending[0]);
      lanes = 0;
      return;
    }
    for (int k = lanes; k < kLanes6; ++k)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) batch.a[i][j][k] = batch.a[i][j][0];
    compute_metrics3(batch, ctx_.s.head<6>(), ctx_.rank_rtol, m, lanes);
    for (int k = 0; k < lanes; ++k) store_metrics(m[k], pending[k]);
    lanes = 0;
  };
  for (std::size_t r = 0; r < count; ++r) {
    double* v = records + r * rs;
    if (!geometry(poses[r], v, Lm)) continue;
    batch.set(lanes, Lm);
    pending[lanes++] = v;
    if (lanes == kLanes6) flush();
  }
  if (lanes > 0) flush();
}

Vec3 SampleEvaluator::evaluate(std::uint64_t index, double* out, double* key) const {
  Vec3 w_c;
  evaluate(index, 1, out, &w_c, key);
  return w_c;
}

void SampleEvaluator::evaluate(std::uint64_t first, std::size_t count, double* out, Vec3* centres,
                               double* keys) const {
  const Layout L(n_points_, true, spec_.fov);
  const bool cone = spec_.orientation.kind == OrientationKind::Cone;
  const std::size_t per = cone ? static_cast<std::size_t>(spec_.orientation.count) : 1;
  const std::size_t rs = static_cast<std::size_t>(L.size);
  thread_local std::vector<Pose> poses;
  thread_local std::vector<double> records, all;
  poses.resize(count * per);
  records.resize(count * per * rs);
  all.resize(all_.size());
  for (std::size_t s = 0; s < count; ++s) {
    centres[s] = spec_.grid.position(first + s);
    for (std::size_t r = 0; r < per; ++r) poses[s * per + r] = orientation_at(first + s, static_cast<int>(r), centres[s]);
  }
  eval_orientations(poses.data(), count * per, records.data());
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint64_t index = first + s;
    double* key = keys ? keys + 3 * s : nullptr;
    if (!cone) {
      const double* one = records.data() + s * rs;
      double* row = out + s * selected_.size();
      Vec2 uv(kNaN, kNaN);
      if (need_uv_) uv = spec_.grid.plane_uv(index);
      for (std::size_t i = 0; i < direct_.size(); ++i) {
        const int j = direct_[i];
        row[i] = j >= 0 ? one[j] : (j == kSlotU ? uv.x() : uv.y());
      }
      if (key) key[0] = one[L.valid], key[1] = one[L.singular], key[2] = one[L.sigma + 5];
      continue;
    }
    {
      std::size_t k = 0;
      if (spec_.grid.planar()) {
        const Vec2 uv = spec_.grid.plane_uv(index);
        all[k++] = uv.x(), all[k++] = uv.y();
      }
      constexpr int nm = sizeof(kConeMetrics) / sizeof(kConeMetrics[0]);
      const int slot[nm] = {L.sigma + 5, L.sigma, L.cond, L.trace, L.detF, L.logdet, L.lmin, L.lmax, L.ratio};
      double mn[nm], mx[nm], sum[nm];
      for (int j = 0; j < nm; ++j) mn[j] = kNaN, mx[j] = kNaN, sum[j] = 0;
      double rmin = kNaN, rmax = kNaN, det_id = kNaN, cyld = kNaN;
      int nvalid = 0;
      for (std::size_t r = 0; r < per; ++r) {
        const double* one = records.data() + (s * per + r) * rs;
        cyld = one[L.cyld];
        if (one[L.valid] == 0) continue;
        if (nvalid == 0) det_id = one[L.det_id];
        ++nvalid;
        for (int j = 0; j < nm; ++j) {
          const double x = one[slot[j]];
          mn[j] = nvalid == 1 ? x : std::min(mn[j], x);
          mx[j] = nvalid == 1 ? x : std::max(mx[j], x);
          sum[j] += x;
        }
        rmin = nvalid == 1 ? one[L.rank] : std::min(rmin, one[L.rank]);
        rmax = nvalid == 1 ? one[L.rank] : std::max(rmax, one[L.rank]);
      }
      all[k++] = det_id;
      all[k++] = det_id > 0 ? 1.0 : (det_id < 0 ? -1.0 : (det_id == 0 ? 0.0 : kNaN));
      if (L.cyl) all[k++] = cyld;
      for (int j = 0; j < nm; ++j) {
        all[k++] = mn[j];
        all[k++] = mx[j];
        all[k++] = nvalid ? sum[j] / nvalid : kNaN;
      }
      all[k++] = rmin, all[k++] = rmax, all[k++] = nvalid;
      all[k++] = nvalid && mn[nm - 1] < spec_.singular_threshold ? 1.0 : 0.0;
      all[k++] = nvalid == spec_.orientation.count ? 1.0 : 0.0;
      if (key) key[0] = all[k - 1], key[1] = all[k - 2], key[2] = mn[0];
    }
    double* row = out + s * selected_.size();
    for (std::size_t i = 0; i < selected_.size(); ++i) row[i] = all[static_cast<std::size_t>(selected_[i])];
  }
}

}  // namespace vsing::map
