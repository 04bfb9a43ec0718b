// singular_set.json from the typed SingularSet (the edge where nlohmann/json meets the singular room).
#include "vsing/singular/singular_set_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "vsing/singular/visibility.h"

namespace vsing::singular {

namespace {
nlohmann::json ss_vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
nlohmann::json ss_num_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json deg_json(double rad) { return std::isfinite(rad) ? nlohmann::json(rad * 180 / M_PI) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const NearSingularSet& s, const std::optional<Intrinsics>& camera) {
  nlohmann::json j;
  j["tau"] = s.tau;
  j["measure"] = "sigma_min/sigma_max of L at the look-at pose to the centroid, every point within 80 deg of the axis";
  j["subsets"] = s.subsets;
  j["seeds"] = s.seeds;
  j["local_minima"] = s.local_minima;
  j["smallest_ratio"] = ss_num_json(s.smallest_ratio);
  j["count"] = s.centres.size();
  nlohmann::json cs = nlohmann::json::array();
  for (const NearCentre& c : s.centres) {
    nlohmann::json e = {{"position", ss_vec_json(c.position)},
                        {"sigma_ratio", c.sigma_ratio},
                        {"subset", c.subset},
                        {"admissible", c.admissible},
                        {"cone_half_angle_deg", deg_json(c.cone_half_angle)}};
    if (camera) e["camera_sees_all"] = camera_sees_all(*camera, c.cone_half_angle);
    cs.push_back(e);
  }
  j["centres"] = cs;
  return j;
}

namespace {
nlohmann::json visibility_json(const SingularSet& s, const std::optional<Intrinsics>& camera) {
  int adm = 0, w30 = 0, w60 = 0, seen = 0;
  for (const SingularCentre& c : s.centres) {
    if (!c.admissible) continue;
    ++adm;
    const double deg = c.cone_half_angle * 180 / M_PI;
    w30 += deg <= 30;
    w60 += deg <= 60;
    if (camera) seen += camera_sees_all(*camera, c.cone_half_angle);
  }
  nlohmann::json j = {{"admissible", adm}, {"within_30deg", w30}, {"within_60deg", w60}};
  if (camera) {
    j["camera_inscribed_half_angle_deg"] = inscribed_half_angle(*camera) * 180 / M_PI;
    j["camera_sees_all"] = seen;
  } else {
    j["camera_inscribed_half_angle_deg"] = nullptr;
    j["camera_sees_all"] = nullptr;
  }
  return j;
}
}  // namespace

nlohmann::json to_json(const SingularSet& s, const std::optional<Intrinsics>& camera) {
  nlohmann::json j;
  j["n_points"] = s.n_points;
  j["kind"] = s.kind();
  j["certified"] = s.certified;
  j["certificate"] = s.certificate;
  j["degeneracy"] = s.degeneracy;
  j["warnings"] = s.warnings;
  if (s.locus.kind == SingularLocus::Kind::Cylinder) {
    const Cylinder& c = s.locus.cylinder;
    j["cylinder"] = {{"center", ss_vec_json(c.center)}, {"axis", ss_vec_json(c.axis)}, {"radius", c.radius}};
  }
  if (s.n_points >= 4 && !s.base.empty()) {
    j["sphere_centre"] = ss_vec_json(s.sphere_centre);
    j["base_points"] = s.base;
    j["eliminant_degree"] = s.eliminant_degree;
    j["real_pairs"] = s.real_pairs;
    j["complex_pairs"] = s.complex_pairs;
    j["projection_tries"] = s.projection_tries;
  }
  j["count"] = s.centres.size();
  int adm = 0;
  nlohmann::json cs = nlohmann::json::array();
  for (const SingularCentre& c : s.centres) {
    adm += c.admissible;
    cs.push_back({{"position", ss_vec_json(c.position)},
                  {"sigma_min", ss_num_json(c.sigma_min)},
                  {"sigma_ratio", ss_num_json(c.sigma_ratio)},
                  {"admissible", c.admissible},
                  {"cone_half_angle_deg", deg_json(c.cone_half_angle)},
                  {"pair", c.pair},
                  {"mirror", ss_vec_json(c.mirror)},
                  {"residual", c.residual},
                  {"error_bound", c.error_bound},
                  {"coincides_with_point", c.coincides_with_point},
                  {"certified", c.certified}});
  }
  j["admissible_count"] = adm;
  j["largest_sigma_min"] = s.largest_sigma_min();
  j["largest_sigma_ratio"] = s.largest_sigma_ratio();
  if (camera)
    for (std::size_t i = 0; i < s.centres.size(); ++i)
      cs[i]["camera_sees_all"] = camera_sees_all(*camera, s.centres[i].cone_half_angle);
  j["centres"] = cs;
  j["visibility"] = visibility_json(s, camera);
  return j;
}

}  // namespace vsing::singular
