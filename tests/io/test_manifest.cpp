// Tests of vsing/io/manifest: outputs, timings and versions in a JSON file written atomically.
#include "vsing/io/manifest.h"

#include <gtest/gtest.h>

#include "support/run_command.h"

using namespace vsing;

TEST(Manifest, RecordsOutputsTimingsAndVersions) {
  test::TempDir d;
  Manifest m("run");
  m.add_output("eval.csv", "csv", "metrics");
  m.set_timing("eval", 0.25);
  m.write(d / "manifest.json");
  const auto j = nlohmann::json::parse(test::slurp(d / "manifest.json"));
  EXPECT_EQ(j["command"], "run");
  EXPECT_EQ(j["outputs"][0]["path"], "eval.csv");
  EXPECT_DOUBLE_EQ(j["timings_s"]["eval"].get<double>(), 0.25);
  EXPECT_EQ(j["versions"]["eigen"], "3.4.0");
}
