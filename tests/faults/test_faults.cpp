// End to end, as a user would meet them: inputs that once crashed vsing (exit 0 or 1 with a message now),
// SIGKILL in the middle of a sweep and of a campaign followed by the same command (outputs byte-identical
// to an uninterrupted run), a file-size limit and a full filesystem during a sweep (non-zero exit, a
// message, nothing that looks complete), and two runs started into one output directory (the second
// refuses, the first finishes as if alone).
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <map>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using vsing::test::run_shell;
using vsing::test::run_vsing;
using vsing::test::slurp;
using vsing::test::TempDir;
using vsing::test::write_text;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const std::string kVsing = std::string("'") + VSING_BINARY + "'";

fs::path points_file(const TempDir& t) {
  const fs::path p = t / "P.csv";
  write_text(p, "X,Y,Z\n0.1,0,0\n-0.05,0.08,0\n-0.07,-0.06,0\n");
  return p;
}

// Every regular file under `dir` (relative path → bytes), without the manifest (it holds the time of the
// run) and the lock file; a JSON summary's "seconds" (the run's duration) is dropped, the rest compared.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "manifest.json" || rel == ".vsing.lock") continue;
    std::string bytes = slurp(e.path());
    if (e.path().extension() == ".json") {
      nlohmann::json j = nlohmann::json::parse(bytes);
      if (j.is_object()) j.erase("seconds");
      bytes = j.dump(1);
    }
    m[rel] = bytes;
  }
  return m;
}

bool looks_complete(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string fn = e.path().filename().string();
    if (fn == "manifest.json" || fn.find(".summary.json") != std::string::npos || e.path().extension() == ".pcd" ||
        e.path().extension() == ".ply")
      return true;
  }
  return false;
}

// A sweep slow enough to be caught mid-way on any machine: 64 orientations per sample, one thread, small
// chunks (about 100 of them), small outputs.
std::string slow_sweep(const fs::path& P, const fs::path& out) {
  return kVsing + " sweep --points " + q(P) +
         " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 161 --cone 64,10 --fields sigma_min_min,trace_F_mean"
         " --chunk-size 256 --threads 1 --no-figures -o " + q(out);
}

// Runs `cmd` in the background, waits until `marker_glob` matches at least `count` files, then SIGKILLs it.
// Returns the shell's report: "killed" when the kill landed mid-run, "finished" when the run ended first.
std::string kill_midway(const std::string& cmd, const std::string& marker_glob, int count) {
  const std::string script =
      "(" + cmd + ") >/dev/null 2>&1 & pid=$!; "
      "while kill -0 $pid 2>/dev/null; do "
      "  n=$(ls " + marker_glob + " 2>/dev/null | wc -l); "
      "  if [ \"$n\" -ge " + std::to_string(count) + " ]; then kill -9 $pid; wait $pid; echo killed; exit 0; fi; "
      "  sleep 0.02; "
      "done; echo finished";
  const auto r = run_shell("sh -c " + q(script));
  return r.out.substr(0, r.out.find('\n'));
}

TEST(Faults, ThreadCountsBeyondTheMachineAreClampedWithANote) {
  TempDir t;
  const auto r = run_vsing("sweep --points " + q(points_file(t)) +
                           " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 11 --threads 65537 --no-figures -o " +
                           q(t / "D"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("vsing: --threads 65537 is more than this machine's"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(t / "D" / "slice.pcd"));
}

TEST(Faults, ASweepStatesItsSizeAndRefusesAbsurdOnes) {
  TempDir t;
  const fs::path P = points_file(t);
  const auto ok = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 11 --no-figures -o " +
                            q(t / "D"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("vsing: map 'slice': 121 samples in 1 chunks; about"), std::string::npos) << ok.err;
  const auto wrap = run_vsing("sweep --points " + q(P) + " --box --extent=-1,1,-1,1,0.1,1 --resolution 4194304 -o " + q(t / "W"));
  EXPECT_EQ(wrap.exit_code, 1);
  EXPECT_NE(wrap.err.find("more than 2^64 (overflow) samples, expected at most 1e12"), std::string::npos) << wrap.err;
  // A quick map's errors name the option, not the line of the section made from the flags.
  EXPECT_EQ(wrap.err.rfind("vsing: error: command line: '--resolution': the map has 4194304 × 4194304 × 4194304", 0), 0u) << wrap.err;
  const auto cone = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --cone 0,10 -o " + q(t / "K"));
  EXPECT_EQ(cone.exit_code, 1);
  EXPECT_EQ(cone.err.rfind("vsing: error: command line: '--cone': ", 0), 0u) << cone.err;
  const auto inverted = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=0.3,-0.3,-0.3,0.3 -o " + q(t / "I"));
  EXPECT_EQ(inverted.err.rfind("vsing: error: command line: '--extent': inverted range", 0), 0u) << inverted.err;
  const auto theta = run_vsing("sweep --points " + q(P) + " --cylindrical --r 0.05,0.2 --z 0.2,0.6 --theta 0,720 -o " + q(t / "T"));
  EXPECT_EQ(theta.exit_code, 1);
  EXPECT_EQ(theta.err.rfind("vsing: error: command line: '--theta': expected a span of at most 360 degrees", 0), 0u) << theta.err;
  EXPECT_FALSE(looks_complete(t / "W"));
  const auto chunks = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 2000 --chunk-size 1 -o " +
                                q(t / "C"));
  EXPECT_EQ(chunks.exit_code, 1);
  EXPECT_NE(chunks.err.find("make 4000000 chunk files, expected at most 1000000: raise chunk_size (--chunk-size) to at least 4"),
            std::string::npos) << chunks.err;
  EXPECT_FALSE(fs::exists(t / "C" / "slice.parts"));
}

TEST(Faults, PcdReadersRefuseTextAndRandomBytes) {
  TempDir t;
  write_text(t / "X.pcd", "this is not a point cloud\n");
  std::string junk;
  for (int i = 0; i < 10000; ++i) junk += static_cast<char>((i * 2654435761u) >> 11);
  write_text(t / "R.pcd", junk);
  for (const char* f : {"X.pcd", "R.pcd"}) {
    const auto c = run_vsing("compare " + q(t / f) + " " + q(t / f));
    EXPECT_EQ(c.exit_code, 1) << f << ": " << c.err;
    EXPECT_NE(c.err.find(std::string("vsing: error: ") + (t / f).string()), std::string::npos) << c.err;
    const auto y = run_vsing("cylinder --samples " + q(t / f) + " -o " + q(t / "cyl"));
    EXPECT_EQ(y.exit_code, 1) << f << ": " << y.err;
    EXPECT_NE(y.err.find((t / f).string()), std::string::npos) << y.err;
  }
}

TEST(Faults, NonRegularInputsAreRefusedNotWaitedOn) {
  TempDir t;
  ASSERT_EQ(run_shell("mkfifo " + q(t / "fifo.csv")).exit_code, 0);
  // `timeout` turns a hang into exit 124: the reader must refuse at once.
  const auto r = run_shell("timeout 60 " + kVsing + " sweep --points " + q(t / "fifo.csv") +
                           " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 -o " + q(t / "D"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("fifo.csv: is a FIFO (named pipe), expected a regular file"), std::string::npos) << r.err;
  const auto z = run_shell("timeout 60 " + kVsing + " sweep --points /dev/zero --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 -o " + q(t / "D"));
  EXPECT_EQ(z.exit_code, 1) << z.err;
  EXPECT_NE(z.err.find("/dev/zero: is a character device"), std::string::npos) << z.err;
}

// 16 points with a field-of-view constraint (4 rows a point) and velocity bounds (12 rows): 76 QP rows,
// beyond the fixed capacity of 64 the solver once had.
TEST(Faults, ServoWithManyPointsAndEveryConstraintRuns) {
  TempDir t;
  std::string pts;
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * M_PI * i / 16, r = 0.05 + 0.03 * (i % 3);
    pts += "  - [" + std::to_string(r * std::cos(a)) + ", " + std::to_string(r * std::sin(a)) + ", 0.0]\n";
  }
  write_text(t / "s.yaml",
             "name: many\npoints:\n" + pts +
                 "camera: {fx: 800, fy: 800, u0: 320, v0: 240, width: 640, height: 480}\n"
                 "servo:\n  dt: 0.01\n  duration: 0.3\n  start: {centre: [0.05, 0.02, 0.5]}\n"
                 "  desired: {centre: [-0.05, -0.02, 0.5]}\n  experiments:\n    - name: qp\n      controller:\n"
                 "        visual: {weight: 1.0, gain: 1.0}\n        regularization: 1.0e-4\n"
                 "        velocity_bounds: {linear: 0.5, angular: 1.0}\n        fov: {margin_px: 10}\n");
  const auto r = run_vsing("servo " + q(t / "s.yaml") + " --no-figures --no-clouds -o " + q(t / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(t / "out" / "qp" / "steps.csv"));
}

TEST(Faults, ASweepKilledMidwayResumesToTheSameBytes) {
  TempDir t;
  const fs::path P = points_file(t);
  ASSERT_EQ(run_shell(slow_sweep(P, t / "ref")).exit_code, 0);
  const std::string how = kill_midway(slow_sweep(P, t / "D"), q(t / "D") + "/slice.parts/*.stats.json", 3);
  ASSERT_EQ(how, "killed") << "the sweep ended before the kill: make slow_sweep() slower";
  EXPECT_FALSE(looks_complete(t / "D"));
  const auto again = run_shell(slow_sweep(P, t / "D") + " 2>&1");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(files_of(t / "D"), files_of(t / "ref"));
}

TEST(Faults, ACampaignKilledMidwayResumesToTheSameBytes) {
  TempDir t;
  const std::string scen = std::string(VSING_TEST_DATA_DIR) + "/scenarios/validate_small.yaml";
  auto cmd = [&](const fs::path& out) {
    return kVsing + " validate " + q(scen) + " --count 64 --no-figures --no-pose-check --threads 1 -o " + q(out);
  };
  ASSERT_EQ(run_shell(cmd(t / "ref")).exit_code, 0);
  const std::string how = kill_midway(cmd(t / "D"), q(t / "D") + "/blocks/*.cloud.csv", 2);
  ASSERT_EQ(how, "killed") << "the campaign ended before the kill";
  const auto again = run_shell(cmd(t / "D") + " 2>&1");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(files_of(t / "D"), files_of(t / "ref"));
}

TEST(Faults, AFileSizeLimitFailsTheSweepWithAMessageAndNothingComplete) {
  TempDir t;
  const fs::path P = points_file(t);
  // 200 × 200 samples of every field: chunk files of ~100 kB each, far beyond a 64 kB limit.
  const auto r = run_shell("sh -c " + q("ulimit -f 128; exec " + kVsing + " sweep --points " + P.string() +
                                        " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 200 --no-figures -o " +
                                        (t / "D").string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("vsing: error: "), std::string::npos) << r.err;
  // The reason (EFBIG) where the writer reports it, else its "write ... failed".
  EXPECT_TRUE(r.err.find("File too large") != std::string::npos || r.err.find("failed") != std::string::npos) << r.err;
  EXPECT_FALSE(looks_complete(t / "D"));
}

TEST(Faults, ASweepLargerThanTheFreeDiskIsRefusedBeforeItStarts) {
  TempDir t;
  const fs::path mnt = t / "small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (not root, or no mount namespace); the ulimit -f test covers writes";
  const fs::path P = points_file(t);
  // The map needs far more than 256 kB: refused before its first chunk, with the way out.
  const auto big = run_vsing("sweep --points " + q(P) + " --slice z=0.5 --extent=-0.3,0.3,-0.3,0.3 --resolution 400 --no-figures -o " +
                             q(mnt / "D"));
  EXPECT_EQ(big.exit_code, 1) << big.err;
  EXPECT_NE(big.err.find("of disk, '" + (mnt / "D").string() + "' has"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("or shard it (--shard i/N"), std::string::npos) << big.err;
  EXPECT_FALSE(looks_complete(mnt / "D"));
  ::umount(mnt.c_str());
}

TEST(Faults, ASecondRunIntoTheSameDirectoryRefusesAndTheFirstFinishesAlone) {
  TempDir t;
  const fs::path P = points_file(t);
  ASSERT_EQ(run_shell(slow_sweep(P, t / "ref")).exit_code, 0);
  const fs::path D = t / "D";
  const std::string script = "(" + slow_sweep(P, D) + ") >" + (t / "first.log").string() +
                             " 2>&1 & pid=$!; "
                             "while [ ! -d " + q(D / "slice.parts") + " ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; " +
                             slow_sweep(P, D) + " 2>&1; echo second=$?; wait $pid; echo first=$?";
  const auto r = run_shell("sh -c " + q(script));
  EXPECT_NE(r.out.find("another vsing run is writing into this directory"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("second=1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("first=0"), std::string::npos) << r.out << slurp(t / "first.log");
  EXPECT_EQ(files_of(D), files_of(t / "ref"));
}

}  // namespace
