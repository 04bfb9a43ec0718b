// Fuzz target: a scenario YAML (structure checks, points, noise, camera, eval poses) and its sweep section
// (map specs with their sizes) as `vsing sweep` and `vsing run` read them.
#include <nlohmann/json.hpp>

#include "fuzz_util.h"
#include "vsing/config/scenario.h"
#include "vsing/map/map_spec.h"
#include "vsing/map/map_spec_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vsing::Scenario sc = vsing::parse_scenario(vsing::fuzz::text(data, size), "fuzz.yaml");
    (void)sc.resolved_yaml();
    if (const auto sw = sc.section("sweep")) {
      for (const auto& m : vsing::map::parse_sweep_section(*sw, sc)) (void)vsing::map::to_json(m).dump();
    }
  } catch (const vsing::Error&) {
  }
  return 0;
}
