// singular_set.json from the typed SingularSet (the edge where nlohmann/json meets the singular room).
#include "vsing/singular/singular_set_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace vsing::singular {

namespace {
nlohmann::json ss_vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
nlohmann::json ss_num_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const SingularSet& s) {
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
  j["centres"] = cs;
  return j;
}

}  // namespace vsing::singular
