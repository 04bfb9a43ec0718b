// Bindings of vsing/map: one map of a `sweep:` section evaluated in memory (the engine's blocks and fields,
// no chunk files), and its summary as `<name>.summary.json` holds it.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>

#include "common.h"
#include "vsing/core/cancel.h"
#include "vsing/io/input_error.h"
#include "vsing/io/memory_budget.h"
#include "vsing/map/map_spec.h"
#include "vsing/map/map_spec_json.h"
#include "vsing/map/sample.h"
#include "vsing/map/sweep.h"
#include "vsing/map/sweep_json.h"

namespace vsing::py {
namespace {

py::dict run_spec(const map::MapSpec& spec, const Scenario& sc, int threads) {
  const EvalContext ctx = make_eval_context(sc);
  const map::SampleEvaluator ev(spec, ctx, sc.camera);
  const std::uint64_t N = spec.grid.size();
  const std::size_t nf = ev.field_count();
  if (N > (1ull << 31)) throw ArgumentError("resolution: " + std::to_string(N) + " samples do not fit in memory here");
  // The rows, the field arrays, the keys and the centres, all doubles: refused before a std::bad_alloc (or the
  // kernel's OOM killer) does it less kindly. The same limit as the commands' ($VSING_MEMORY_LIMIT lowers it).
  const double bytes = static_cast<double>(N) * static_cast<double>(2 * nf + 6) * sizeof(double);
  try {
    check_memory("arguments", "resolution", bytes, std::to_string(N) + " samples of " + std::to_string(nf) + " fields",
                 "fewer samples or fields (vsing sweep writes a large map to disk in chunks)");
  } catch (const InputError& e) {
    throw ArgumentError(e.field() + ": " + e.message());
  }
  std::vector<double> rows(N * nf), keys(3 * N);
  py::array_t<double> centres({static_cast<py::ssize_t>(N), py::ssize_t(3)});
  double* cp = centres.mutable_data();
  constexpr std::uint64_t kBlock = 256;  // the engine's block: the batched metrics see as many poses
  const std::uint64_t blocks = (N + kBlock - 1) / kBlock;
  const std::size_t per = spec.orientation.kind == map::OrientationKind::Cone ? static_cast<std::size_t>(spec.orientation.count) : 1;
  const std::size_t sub = std::max<std::size_t>(1, std::min<std::size_t>(kBlock, 4096 / per));
  interruptible([&] {
    const CancelToken* cancel = current_cancel_token();
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, blocks, 4), [&](const tbb::blocked_range<std::uint64_t>& r) {
        std::vector<Vec3> c(kBlock);
        for (std::uint64_t b = r.begin(); b != r.end(); ++b) {
          const std::uint64_t lo = b * kBlock;
          const std::size_t count = static_cast<std::size_t>(std::min(kBlock, N - lo));
          // A cone map evaluates K orientations per sample: a block of 256 samples of 10⁵ orientations is
          // a minute of work. Its samples go by sub-blocks of ~4096 orientations, the cancel token polled
          // between them (the bytes do not depend on the grouping: the batched kernels give one matrix's bytes).
          for (std::size_t s0 = 0; s0 < count; s0 += sub) {
            throw_if_cancelled(cancel);
            const std::size_t m = std::min(sub, count - s0);
            ev.evaluate(lo + s0, m, rows.data() + (lo + s0) * nf, c.data() + s0, keys.data() + 3 * (lo + s0));
          }
          for (std::size_t s = 0; s < count; ++s)
            for (int k = 0; k < 3; ++k) cp[3 * (lo + s) + k] = c[s][k];
        }
      });
    });
  });  // always in a worker thread: a small grid can be long (a cone of 10⁵ orientations per sample)
  // The summary the engine writes, from the same doubles (the files hold floats, the ranges doubles).
  const nlohmann::json mj = map::to_json(spec);
  const std::vector<std::string> names = mj.at("fields");
  std::uint64_t valid = 0, singular = 0, min_index = 0;
  double min_sigma = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> fmin(nf, std::numeric_limits<double>::quiet_NaN()), fmax = fmin;
  for (std::uint64_t i = 0; i < N; ++i) {
    const double* key = &keys[3 * i];
    if (key[0] == 0) continue;
    ++valid;
    singular += key[1] != 0;
    if (std::isfinite(key[2]) && !(key[2] >= min_sigma)) min_sigma = key[2], min_index = i;
    for (std::size_t f = 0; f < nf; ++f) {
      const double v = rows[i * nf + f];
      if (!std::isfinite(v)) continue;
      if (!(v >= fmin[f])) fmin[f] = v;
      if (!(v <= fmax[f])) fmax[f] = v;
    }
  }
  // The engine's typed summary and its writer; only outputs stays empty (nothing is written).
  map::MapSummary sm;
  sm.map = spec.name;
  sm.samples = N;
  sm.valid = valid;
  sm.singular = singular;
  sm.singular_threshold = mj.at("singular_threshold").get<double>();
  sm.planar = mj.at("grid").contains("u");
  if (std::isfinite(min_sigma))
    sm.min_sigma_min = map::SigmaMinimum{min_sigma, min_index, Vec3(cp[3 * min_index], cp[3 * min_index + 1], cp[3 * min_index + 2])};
  sm.fields = names;
  for (std::size_t f = 0; f < nf; ++f) sm.ranges.emplace_back(fmin[f], fmax[f]);
  nlohmann::json s = map::to_json(sm);
  s.erase("outputs");
  s["grid"] = mj.at("grid");
  s["orientation"] = mj.at("orientation");
  s["scene"] = map::scene_json(ctx, sc.camera);

  py::dict fields;
  for (std::size_t f = 0; f < nf; ++f) {
    py::array_t<double> col(static_cast<py::ssize_t>(N));
    double* d = col.mutable_data();
    for (std::uint64_t i = 0; i < N; ++i) d[i] = rows[i * nf + f];
    fields[py::str(names[f])] = col;
  }
  py::tuple shape;
  const auto& g = spec.grid;
  switch (g.kind) {
    case map::GridKind::Plane: shape = py::make_tuple(g.b.n, g.a.n); break;
    case map::GridKind::Box:
    case map::GridKind::Cylindrical: shape = py::make_tuple(g.c.n, g.b.n, g.a.n); break;
    case map::GridKind::List: shape = py::make_tuple(static_cast<long>(N)); break;
  }
  py::dict d;
  d["name"] = spec.name, d["centres"] = centres, d["fields"] = fields, d["summary"] = from_json(s), d["shape"] = shape;
  d["spec"] = from_json(mj);
  return d;
}

py::dict sweep_section(const std::shared_ptr<Scenario>& sc, const py::object& section, const py::object& name_obj,
                       const py::object& threads_obj) {
  const int threads = threads_arg(threads_obj);
  const std::string name = str_arg(name_obj, "name");
  std::vector<map::MapSpec> maps;
  if (section.is_none()) {
    const auto sw = sc->section("sweep");
    if (!sw) throw InputError(sc->file.string(), 0, "sweep", "the scenario has no 'sweep:' section");
    maps = map::parse_sweep_section(*sw, *sc);
  } else {
    maps = map::parse_sweep_section(section_from_dict(section, "sweep"), *sc);
  }
  if (maps.empty()) throw InputError(sc->file.string(), 0, "sweep.maps", "no maps");
  if (name.empty()) return run_spec(maps.front(), *sc, threads);
  std::string known;
  for (const auto& m : maps) {
    if (m.name == name) return run_spec(m, *sc, threads);
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw ArgumentError("name: no map named '" + name + "' in the sweep section (maps: " + known + ")");
}

py::list map_names(const std::shared_ptr<Scenario>& sc) {
  py::list l;
  const auto sw = sc->section("sweep");
  if (!sw) return l;
  for (const auto& m : map::parse_sweep_section(*sw, *sc)) l.append(m.name);
  return l;
}

}  // namespace

void bind_map(py::module_& m) {
  m.def("sweep", &sweep_section, py::arg("scenario"), py::arg("section") = py::none(), py::arg("name") = "",
        py::arg("threads") = 0, "One map of a sweep section (dict or the scenario's), evaluated in memory.");
  m.def("map_names", &map_names, py::arg("scenario"), "Names of the maps of the scenario's sweep section.");
}

}  // namespace vsing::py
