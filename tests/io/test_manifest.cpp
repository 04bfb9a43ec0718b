// Tests of vsing/io/manifest: outputs, timings and versions in a JSON file written atomically.
#include "vsing/io/manifest.h"

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"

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

// One OutputFile type for writers and manifests: what a writer returns is recorded (with a stage's prefix)
// and read back by manifest_outputs as the same three strings.
TEST(Manifest, OutputFilesRoundTripWithTheirPrefix) {
  test::TempDir d;
  Manifest m("run");
  const OutputFile written{"samples.pcd", "pcd", "singular samples"};
  m.add_output(written);
  m.add_output(written, "cylinder/");
  m.write(d / "manifest.json");
  const std::vector<OutputFile> back = manifest_outputs(read_manifest(d / "manifest.json"), "manifest.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].path, "samples.pcd");
  EXPECT_EQ(back[1].path, "cylinder/samples.pcd");
  for (const OutputFile& f : back) {
    EXPECT_EQ(f.kind, "pcd");
    EXPECT_EQ(f.description, "singular samples");
  }
}

// read_manifest / manifest_outputs: a JSON object whose "outputs" is a list of {path, kind, description}
// with relative paths inside the directory; anything else is an InputError naming the file and the field.
TEST(Manifest, ReadsOnlyManifestsOfTheExpectedShape) {
  test::TempDir d;
  const auto expect = [&](const std::string& text, const std::string& part) {
    test::write_text(d / "manifest.json", text);
    try {
      (void)read_manifest(d / "manifest.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos) << e.what();
    }
  };
  expect("{\"outputs\": \"x\"}", "'outputs': found a string, expected a list of {path, kind, description}");
  expect("[1, 2]", "the manifest is a JSON array, expected an object");
  expect("{\"outputs\": [3]}", "'outputs[0]': found a number");
  expect("{\"outputs\": [{\"kind\": \"csv\"}]}", "'outputs[0].path': missing");
  expect("{\"outputs\": [{\"path\": 7}]}", "'outputs[0].path': found a number, expected a string");
  expect("{\"outputs\": [{\"path\": \"a.csv\", \"kind\": []}]}", "'outputs[0].kind': found a array");
  expect("{\"outputs\": [{\"path\": \"/etc/passwd\"}]}", "expected a relative path inside the directory");
  expect("{\"outputs\": [{\"path\": \"maps/../../x\"}]}", "expected a relative path inside the directory");
  expect("{\"outputs\": [", "not valid JSON");
  Manifest m("sweep");
  m.add_output("maps/h.csv", "csv", "map 'h'");
  m.write(d / "manifest.json");
  const auto v = manifest_outputs(read_manifest(d / "manifest.json"), "manifest.json");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "maps/h.csv");
  EXPECT_EQ(v[0].kind, "csv");
}

// retire_previous_outputs, on a rerun of the same command, removes the previous manifest and the regular
// files it listed, nothing else: not
// a file it did not list, not a link (nor what it points at), not a file reached through a linked
// directory, not one of the command's inputs.
TEST(Manifest, RetiresOnlyTheOutputsThePreviousManifestListed) {
  test::TempDir d;
  const auto dir = d / "out";
  std::filesystem::create_directories(dir / "maps");
  std::filesystem::create_directories(d / "other");
  for (const char* f : {"a.csv", "maps/h.csv", "input.csv", "notes.txt"}) test::write_text(dir / f, "x");
  test::write_text(d / "elsewhere.csv", "keep");
  test::write_text(d / "other" / "b.csv", "keep");
  std::filesystem::create_symlink(d / "elsewhere.csv", dir / "link.csv");
  std::filesystem::create_directory_symlink(d / "other", dir / "linked");
  Manifest m("run");
  for (const char* f : {"a.csv", "maps/h.csv", "input.csv", "link.csv", "linked/b.csv", "gone.csv"}) m.add_output(f, "csv", "");
  m.write(dir / "manifest.json");
  protect_input(dir / "input.csv");
  // Another command's manifest (a cylinder run into a sweep's directory): its results stay, manifest too.
  EXPECT_EQ(retire_previous_outputs(dir, "cylinder"), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "manifest.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a.csv"));
  EXPECT_EQ(retire_previous_outputs(dir, "run"), 2);  // a rerun: a.csv and maps/h.csv
  EXPECT_FALSE(std::filesystem::exists(dir / "manifest.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "maps" / "h.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "input.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.csv"));
  EXPECT_EQ(test::slurp(d / "elsewhere.csv"), "keep");
  EXPECT_EQ(test::slurp(d / "other" / "b.csv"), "keep");
  // A manifest vsing cannot read names nothing: only it goes.
  test::write_text(dir / "manifest.json", "{\"outputs\": \"x\"}");
  EXPECT_EQ(retire_previous_outputs(dir, "run"), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "manifest.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
  EXPECT_EQ(retire_previous_outputs(dir, "run"), 0);  // no manifest: nothing to do
}
