// Fuzz target: the PCD reader (vsing's header checks, then PCL's parser, then the field layout).
#include <pcl/console/print.h>

#include "fuzz_util.h"
#include "vsing/export/point_cloud.h"
#include "vsing/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // PCL's own complaints would flood the log
    return true;
  }();
  (void)quiet;
  try {
    const vsing::PointCloud c = vsing::read_pcd(vsing::fuzz::scratch_file(vsing::fuzz::text(data, size), ".pcd"));
    if (c.size() > 0) (void)c.field_count();
  } catch (const vsing::Error&) {
  }
  return 0;
}
