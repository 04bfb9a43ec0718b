// The JSON of the reconstruction results.
#include "vsing/reconstruct/reconstruct_json.h"


#include <cmath>
#include <nlohmann/json.hpp>

namespace vsing::reconstruct {

namespace {
nlohmann::json fit_json(const CylinderFit& f, const Points3& pts, const std::optional<Cylinder>& analytic,
                        const Vec3& at, double eps) {
  nlohmann::json j;
  j["method"] = f.method;
  j["found"] = f.found;
  j["seconds"] = f.seconds;
  if (!f.note.empty()) j["note"] = f.note;
  if (f.method == "cgal_efficient_ransac") j["cylinders_detected"] = f.shapes;
  if (f.method == "nlopt_polish") j["evaluations"] = f.evaluations;
  if (!f.found) return j;
  j["cylinder"] = to_json(f.cylinder);
  j["inliers_own"] = f.inliers;
  j["rms_own_inliers"] = f.rms;
  j["inliers"] = count_inliers(pts, f.cylinder, eps);
  j["rms_all_samples"] = rms_distance(pts, f.cylinder);
  if (analytic) j["vs_analytic"] = to_json(compare_cylinders(f.cylinder, *analytic, at));
  return j;
}
}  // namespace

nlohmann::json to_json(const Cylinder& c) {
  return {{"axis_point", {c.center.x(), c.center.y(), c.center.z()}},
          {"axis_direction", {c.axis.x(), c.axis.y(), c.axis.z()}},
          {"radius", c.radius}};
}

nlohmann::json to_json(const CylinderComparison& c) {
  return {{"axis_angle_deg", c.axis_angle_deg},
          {"axis_offset", c.axis_offset},
          {"radius_error_abs", c.radius_abs},
          {"radius_error_rel", c.radius_rel}};
}

nlohmann::json result_json(const Reconstruction& r) {
  const CylinderFit* b = r.best();
  if (!b) return {{"fit", "none"}};
  nlohmann::json j = {{"fit", b->method}, {"cylinder", to_json(b->cylinder)}};
  if (const auto v = r.best_vs_analytic()) j["vs_analytic"] = to_json(*v);
  return j;
}

nlohmann::json to_json(const Reconstruction& r) {
  const SweepBox& box = r.box;
  nlohmann::json j;
  j["input"] = r.input;
  j["field"] = r.field;
  j["object_points"] = nlohmann::json::array();
  for (const Vec3& p : r.object_points) j["object_points"].push_back({p.x(), p.y(), p.z()});
  const Vec3 at = r.comparison_point();
  j["box"] = {{"origin", {box.origin.x(), box.origin.y(), box.origin.z()}},
              {"axes_columns", {{box.w_R_b(0, 0), box.w_R_b(1, 0), box.w_R_b(2, 0)},
                                {box.w_R_b(0, 1), box.w_R_b(1, 1), box.w_R_b(2, 1)},
                                {box.w_R_b(0, 2), box.w_R_b(1, 2), box.w_R_b(2, 2)}}},
              {"step", {box.step.x(), box.step.y(), box.step.z()}},
              {"nodes", {box.n.x(), box.n.y(), box.n.z()}},
              {"centre", {at.x(), at.y(), at.z()}}};
  j["samples"] = {{"method", r.samples.method}, {"count", r.samples.size()}, {"edges_examined", r.samples.edges}};
  const double eps = r.inlier_threshold();
  j["inlier_threshold"] = eps;
  j["fits"] = {{"cgal", fit_json(r.cgal, r.samples.points, r.analytic, at, eps)},
               {"pcl", fit_json(r.pcl, r.samples.points, r.analytic, at, eps)},
               {"polished", fit_json(r.polished, r.samples.points, r.analytic, at, eps)}};
  nlohmann::json agree;
  if (r.cgal.found && r.pcl.found) agree["cgal_vs_pcl"] = to_json(compare_cylinders(r.cgal.cylinder, r.pcl.cylinder, at));
  if (r.polished.found && r.cgal.found) agree["cgal_vs_polished"] = to_json(compare_cylinders(r.cgal.cylinder, r.polished.cylinder, at));
  if (r.polished.found && r.pcl.found) agree["pcl_vs_polished"] = to_json(compare_cylinders(r.pcl.cylinder, r.polished.cylinder, at));
  j["agreement"] = agree;
  if (r.analytic) {
    j["analytic"] = to_json(*r.analytic);
    j["analytic"]["rms_all_samples"] = rms_distance(r.samples.points, *r.analytic);
    j["analytic"]["inliers"] = count_inliers(r.samples.points, *r.analytic, eps);
  }
  j["result"] = result_json(r);
  j["seconds"] = {{"sampling_or_reading", r.seconds_sampling}, {"singular_samples", r.seconds_samples},
                  {"total", r.seconds_total}};
  return j;
}

nlohmann::json to_json(const IsolatedReport& r) {
  nlohmann::json j;
  j["cylinder_expected"] = false;
  j["points"] = r.points;
  j["nodes"] = r.nodes;
  j["grid_min_ratio"] = r.grid_min_ratio;
  j["grid_argmin"] = {r.grid_argmin.x(), r.grid_argmin.y(), r.grid_argmin.z()};
  j["singular_positions"] = r.singular_count();
  nlohmann::json ms = nlohmann::json::array();
  for (const auto& m : r.minima)
    ms.push_back({{"position", {m.position.x(), m.position.y(), m.position.z()}},
                  {"sigma_min_over_sigma_max", m.ratio},
                  {"sigma_min", m.sigma_min},
                  {"singular", m.singular}});
  j["local_minima"] = ms;
  j["verdict"] = r.verdict();
  return j;
}

}  // namespace vsing::reconstruct
