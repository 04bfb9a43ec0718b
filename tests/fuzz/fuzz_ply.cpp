// Fuzz target: the PLY reader (header, vertex count against the file size, binary and ASCII bodies).
#include "fuzz_util.h"
#include "vsing/export/point_cloud.h"
#include "vsing/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vsing::PointCloud c = vsing::read_ply(vsing::fuzz::scratch_file(vsing::fuzz::text(data, size), ".ply"));
    if (c.size() > 0) (void)c.field_count();
  } catch (const vsing::Error&) {
  }
  return 0;
}
