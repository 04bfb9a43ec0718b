// The JSON of a sweep's summary and scene.
#include "vsing/map/sweep_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "vsing/config/schema_json.h"

namespace vsing::map {

namespace {
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const MapSummary& s) {
  nlohmann::json j = config::to_json(s);  // the schema's members; its custom ones below
  if (const auto& m = s.min_sigma_min)
    j["min_sigma_min"] = {{"value", m->value}, {"index", m->index}, {"position", {m->position.x(), m->position.y(), m->position.z()}}};
  else
    j["min_sigma_min"] = nullptr;
  nlohmann::json ranges = nlohmann::json::object();
  for (std::size_t f = 0; f < s.fields.size() && f < s.ranges.size(); ++f)
    ranges[s.fields[f]] = {num(s.ranges[f].first), num(s.ranges[f].second)};
  j["ranges"] = ranges;
  j["fields"] = s.fields;
  j["outputs"] = s.outputs;
  return j;
}

nlohmann::json scene_json(const EvalContext& ctx, const std::optional<Intrinsics>& camera) {
  nlohmann::json pts = nlohmann::json::array(), s = nlohmann::json::array();
  for (const auto& p : ctx.points) pts.push_back({p.x(), p.y(), p.z()});
  for (int i = 0; i < ctx.s.size(); ++i) s.push_back(ctx.s[i]);
  nlohmann::json j = {{"points", pts}, {"information_diagonal", s}, {"rank_rtol", ctx.rank_rtol}, {"z_min", ctx.z_min}};
  if (ctx.cylinder())
    j["cylinder"] = {{"centre", {ctx.cylinder()->center.x(), ctx.cylinder()->center.y(), ctx.cylinder()->center.z()}},
                     {"axis", {ctx.cylinder()->axis.x(), ctx.cylinder()->axis.y(), ctx.cylinder()->axis.z()}},
                     {"radius", ctx.cylinder()->radius}};
  j["singular_kind"] = to_string(ctx.singular.kind);
  // n >= 4: the exact singular centres (the map figures mark them; the singular_distance field measures to them).
  for (const Vec3& c : ctx.singular.centres) j["singular_centres"].push_back({c.x(), c.y(), c.z()});
  if (camera)
    j["camera"] = {{"fx", camera->fx}, {"fy", camera->fy}, {"u0", camera->u0}, {"v0", camera->v0},
                   {"width", camera->width}, {"height", camera->height}};
  return j;
}

}  // namespace vsing::map
