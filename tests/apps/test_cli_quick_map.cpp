// `vsing sweep`'s quick map goes through the library's quick_map (vsing/map/quick_map.h): a bad request is one
// error line naming the flag of the request's member, with the library's message, the same text vsing.sweep
// gives under the keyword of the same name (tests/python/test_sweep.py::test_quick_map_errors_are_the_clis);
// nothing is written.
#include <gtest/gtest.h>

#include "support/run_command.h"

namespace fs = std::filesystem;
using vsing::test::run_vsing;
using vsing::test::TempDir;
using vsing::test::write_text;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CliQuickMap, ABadRequestNamesTheFlagWithTheLibrarysMessage) {
  TempDir d;
  write_text(d / "P.csv", "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  const std::string base = "sweep --points " + q(d / "P.csv") + " --no-figures -o " + q(d / "out") + " ";
  // (flags, the whole error line): the messages are quick_map.cpp's and map_spec.cpp's, written out here
  // by hand; the flag is "--" + the member with '_' as '-' (--roll, --azimuth, --theta for roll_deg,
  // azimuth_deg, theta_deg).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--slice w=1 --extent=-0.3,0.3,-0.3,0.3",
       "command line: '--slice': expected x=VALUE, y=VALUE, z=VALUE, vertical, box or cylindrical, found 'w=1'"},
      {"--slice z=0.5 --extent=0,1", "command line: '--extent': expected 4 numbers (u_lo, u_hi, v_lo, v_hi), found 2: [0, 1]"},
      {"--slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --cone 2.5,10",
       "command line: '--cone': expected K, the orientations per centre, a whole number, found 2.5"},
      {"--slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --look-at nowhere",
       "command line: '--look-at': expected 'centroid', 'circumcentre' or a point [x, y, z], found 'nowhere'"},
      {"--slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 3 --singular-threshold 2",
       "command line: '--singular-threshold': expected a number in (0, 1], found 2"},
      {"--cylindrical --z 0,1 --resolution 3",
       "command line: '--r': expected 2 numbers (lo, hi: radii about the cylinder's axis), found none"},
      {"--box --extent=0,1,0,1 --resolution 3",
       "command line: '--extent': expected 6 numbers (x_lo, x_hi, y_lo, y_hi, z_lo, z_hi), found 4: [0, 1, 0, 1]"},
  };
  for (const auto& [flags, line] : cases) {
    const auto r = run_vsing(base + flags);
    EXPECT_EQ(r.exit_code, 1) << flags << "\n" << r.err;
    EXPECT_EQ(r.err, "vsing: error: " + line + "\n") << flags;
    EXPECT_FALSE(fs::exists(d / "out")) << flags;
  }
}

}  // namespace
