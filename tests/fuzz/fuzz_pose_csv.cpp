// Fuzz target: point files (X,Y,Z, then the scene checks) and pose files ([id,]cx,cy,cz,qw,qx,qy,qz).
#include "fuzz_util.h"
#include "vsing/io/csv.h"
#include "vsing/io/pose_csv.h"
#include "vsing/config/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vsing::CsvTable t = vsing::CsvTable::parse(vsing::fuzz::text(data, size), "fuzz.csv");
    try {
      const vsing::Points3 p = vsing::points_from_table(t);
      vsing::validate_points(p, "fuzz.csv", 0, "points");
      if (p.size() == 3) (void)vsing::scenario_from_points(p, "fuzz").cylinder();
    } catch (const vsing::Error&) {
    }
    bool id = false;
    for (const auto& r : vsing::poses_from_table(t, &id)) (void)r.w_T_c.to_camera(vsing::Vec3(0, 0, 0));
  } catch (const vsing::Error&) {
  }
  return 0;
}
