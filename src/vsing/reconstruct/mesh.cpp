// Tessellation of a cylinder clipped to a (possibly rotated) box: Sutherland–Hodgman on each triangle.
#include <algorithm>
#include <cmath>
#include <map>

#include "vsing/reconstruct/cylinder_fit.h"

namespace vsing::reconstruct {

TriangleMesh cylinder_mesh_in_box(const Cylinder& c, const SweepBox& box, int segments) {
  const Vec3 a = c.axis.normalized();
  const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = a.cross(t).normalized(), v = a.cross(u);
  const Vec3 e = box.extent();
  double smin = 1e300, smax = -1e300;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner = box.origin + box.w_R_b * Vec3(k & 1 ? e[0] : 0, k & 2 ? e[1] : 0, k & 4 ? e[2] : 0);
    const double s = a.dot(corner - c.center);
    smin = std::min(smin, s);
    smax = std::max(smax, s);
  }
  segments = std::max(segments, 8);
  const double arc = 2 * M_PI * c.radius / segments;
  const int rings = std::clamp(static_cast<int>(std::ceil((smax - smin) / std::max(arc, 1e-300))), 1, 1024);
  auto surf = [&](int i, int j) {
    const double phi = 2 * M_PI * (i % segments) / segments, s = smin + (smax - smin) * j / rings;
    return Vec3(c.center + s * a + c.radius * (std::cos(phi) * u + std::sin(phi) * v));
  };
  // Box frame coordinates: inside when 0 <= b_k <= e_k.
  auto to_box = [&](const Vec3& w) { return Vec3(box.w_R_b.transpose() * (w - box.origin)); };
  TriangleMesh m;
  std::map<std::array<long long, 3>, int> ids;
  const double q = 1e-9 * std::max(e.maxCoeff(), c.radius);
  auto vid = [&](const Vec3& w) {
    const std::array<long long, 3> key{std::llround(w.x() / q), std::llround(w.y() / q), std::llround(w.z() / q)};
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const int id = static_cast<int>(m.vertices.size());
    m.vertices.push_back(w);
    ids.emplace(key, id);
    return id;
  };
  auto clip = [&](std::vector<Vec3> poly) {
    for (int plane = 0; plane < 6 && !poly.empty(); ++plane) {
      const int k = plane / 2;
      auto dist = [&](const Vec3& w) {
        const double b = to_box(w)[k];
        return plane % 2 == 0 ? b : e[k] - b;
      };
      std::vector<Vec3> out;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& P = poly[i];
        const Vec3& Q = poly[(i + 1) % poly.size()];
        const double dp = dist(P), dq = dist(Q);
        if (dp >= 0) out.push_back(P);
        if ((dp >= 0) != (dq >= 0)) out.push_back(P + (dp / (dp - dq)) * (Q - P));
      }
      poly.swap(out);
    }
    if (poly.size() < 3) return;
    std::vector<int> id;
    for (const Vec3& w : poly) {
      const int i = vid(w);
      if (id.empty() || (id.back() != i && id.front() != i)) id.push_back(i);
    }
    for (std::size_t i = 1; i + 1 < id.size(); ++i) m.faces.push_back({id[0], id[i], id[i + 1]});
  };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const Vec3 p00 = surf(i, j), p10 = surf(i + 1, j), p01 = surf(i, j + 1), p11 = surf(i + 1, j + 1);
      clip({p00, p10, p11});
      clip({p00, p11, p01});
    }
  return m;
}

}  // namespace vsing::reconstruct
