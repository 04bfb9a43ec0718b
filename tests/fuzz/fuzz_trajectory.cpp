// Fuzz target: trajectory files, TUM (`t tx ty tz qx qy qz qw`) or pose CSV with a time column.
#include "fuzz_util.h"
#include "vsing/io/input_error.h"
#include "vsing/temporal/trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto tr = vsing::temporal::read_trajectory(vsing::fuzz::scratch_file(vsing::fuzz::text(data, size), ".txt"), 0.1);
    (void)tr.size();
  } catch (const vsing::Error&) {
  }
  return 0;
}
