// Shared by the map tests: the default scenario's points and a scenario with a `sweep:` section from text.
#pragma once

#include <string>

#include "vsing/config/scenario.h"
#include "vsing/map/map_spec.h"

namespace vsing::test {

inline const char* kTablePoints = "points:\n  - [0.10, 0.00, 0.0]\n  - [-0.05, 0.08, 0.0]\n  - [-0.07, -0.06, 0.0]\n";

inline Scenario map_scenario(const std::string& sweep_yaml, const std::string& extra = "") {
  return parse_scenario(std::string("name: t\n") + kTablePoints + extra + "sweep:\n" + sweep_yaml, "test.yaml");
}

inline std::vector<map::MapSpec> maps_of(const Scenario& sc) { return map::parse_sweep_section(*sc.section("sweep"), sc); }

}  // namespace vsing::test
