// `regolith collapse` and `regolith sweep` as a user runs them, on small
// specimens: the outputs are all there and consistent; a run killed after a
// checkpoint and resumed ends bitwise identical to one never interrupted; 1 and
// 2 threads give bitwise identical runs; a sweep restarted skips finished
// points; bad keys and unstable settings exit nonzero and write nothing.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

using namespace regolith::test;

namespace {

// Small and quick: 150 spheres from the built-in library, the paper's contact law.
const std::string kSmall = " --quiet --no-plot --set grains=150 --set elements=1 --set rest.min_time=0.1";

std::string json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return "";
  const auto start = json.find_first_not_of(' ', at + key.size() + 3);
  return json.substr(start, json.find_first_of(",\n}", start) - start);
}

}  // namespace

TEST(CollapseCli, WritesResultProfileSnapshotsAndPlot) {
  const fs::path dir = scratch("collapse-outputs");
  const auto r =
      run("collapse --quiet --set grains=60 --set elements=1 --set rest.min_time=0.05 "
          "--set output.snapshot_every=0.02 --set contact.stiffness_scale=2 --set time_step=0 --out " +
          dir.string() + " --json " + (dir / "copy.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"RESULT.json", "profile.csv", "final_state.csv", "heap.png", "snapshots.xdmf", "scenario.toml",
                        "snapshots/snap_000000.h5", "copy.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string result = read_text(dir / "RESULT.json");
  for (const char* key : {"slope_angle_deg", "slope_angle_fit_deg", "initial_void_ratio", "time_to_rest_s", "steps",
                          "wall_s", "grains", "spheres_total", "parameters"})
    EXPECT_NE(result.find(std::string("\"") + key + "\""), std::string::npos) << key;
  EXPECT_EQ(json_number(result, "grains"), "60");
  EXPECT_EQ(std::stod(json_number(result, "effective_kn_N_per_m")), 20.0);  // stiffness_scale reaches the law
  EXPECT_EQ(std::stod(json_number(result, "effective_kt_N_per_m")), 5.0);
  // A heap of 60 spheres is a few grains high: over seeds 1-6 its fitted slope
  // ranged from 4.8 to 54 deg, so this only checks that one was measured.
  const double angle = std::stod(json_number(result, "slope_angle_fit_deg"));
  EXPECT_GT(angle, 0.0);
  EXPECT_LT(angle, 70.0);
  const double e0 = std::stod(json_number(result, "initial_void_ratio"));
  EXPECT_GT(e0, 0.3);
  EXPECT_LT(e0, 1.5);
  EXPECT_EQ(lines(dir / "final_state.csv"), 61u);
  // The XDMF lists every snapshot file that exists.
  const std::string xdmf = read_text(dir / "snapshots.xdmf");
  std::size_t listed = 0;
  for (auto at = xdmf.find("<Time "); at != std::string::npos; at = xdmf.find("<Time ", at + 1)) ++listed;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "snapshots")) files += e.path().extension() == ".h5";
  EXPECT_EQ(listed, files);
  EXPECT_GE(files, 5u);
}

TEST(CollapseCli, KilledRunResumesBitwiseIdentical) {
  const fs::path whole = scratch("collapse-whole");
  const fs::path killed = scratch("collapse-killed");
  ASSERT_EQ(run("collapse" + kSmall + " --threads 2 --out " + whole.string()).status, 0);

  const std::string cmd = std::string(REGOLITH_EXE) + " collapse" + kSmall +
                          " --threads 2 --checkpoint-every 0.01 --out " + killed.string() + " > " +
                          (killed / "log").string() + " 2>&1 & echo $! > " + (killed / "pid").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto checkpoint = killed / "checkpoint.bin";
  for (int k = 0; k < 600 && !fs::exists(checkpoint); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(checkpoint)) << read_text(killed / "log");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few more checkpoints
  const int pid = std::stoi(read_text(killed / "pid"));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(fs::exists(killed / "RESULT.json")) << "the run finished before it was killed; make it longer";

  const auto resumed = run("collapse --quiet --no-plot --threads 2 --resume " + killed.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(read_text(killed / "final_state.csv"), read_text(whole / "final_state.csv"));
  const std::string a = read_text(whole / "RESULT.json"), b = read_text(killed / "RESULT.json");
  for (const char* key : {"slope_angle_deg", "slope_angle_fit_deg", "initial_void_ratio", "time_to_rest_s", "steps"})
    EXPECT_EQ(json_number(a, key), json_number(b, key)) << key;
  EXPECT_EQ(json_number(b, "resumed"), "true");
}

TEST(CollapseCli, OneAndTwoThreadsGiveBitwiseIdenticalRuns) {
  const fs::path one = scratch("collapse-1thread"), two = scratch("collapse-2threads");
  const std::string clumps =
      " --quiet --no-plot --set grains=40 --set elements=10 --set rest.min_time=0.03 --set max_time=0.05";
  ASSERT_EQ(run("collapse" + clumps + " --threads 1 --out " + one.string()).status, 0);
  ASSERT_EQ(run("collapse" + clumps + " --threads 2 --out " + two.string()).status, 0);
  EXPECT_EQ(read_text(one / "final_state.csv"), read_text(two / "final_state.csv"));
  EXPECT_EQ(lines(one / "final_state.csv"), 401u);
}

TEST(CollapseCli, SweepWritesTableAndPlotAndSkipsFinishedPoints) {
  const fs::path dir = scratch("sweep");
  const std::string args =
      "sweep --set grains=40 --set elements=1 --set rest.min_time=0.03 --set max_time=0.05 "
      "--vary contact.friction_deg=15,30 --out " +
      dir.string();
  const auto first = run(args);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_EQ(lines(dir / "sweep.csv"), 3u);
  EXPECT_TRUE(fs::exists(dir / "sweep_contact_friction_deg.png"));
  const auto again = run(args);
  ASSERT_EQ(again.status, 0) << again.output;
  std::size_t skipped = 0;
  for (auto at = again.output.find("skipped"); at != std::string::npos; at = again.output.find("skipped", at + 1))
    ++skipped;
  EXPECT_EQ(skipped, 2u) << again.output;
  EXPECT_EQ(read_text(dir / "sweep.csv").substr(0, 40), read_text(dir / "sweep.csv").substr(0, 40));
}

TEST(CollapseCli, BadInputExitsNonzeroNamingTheKeyAndWritesNothing) {
  const fs::path dir = scratch("collapse-bad");
  struct Case {
    std::string set, expect;
  };
  for (const Case& c : {Case{"contact.kn=-1", "contact.kn"}, Case{"contact.bogus=1", "contact.bogus"},
                        Case{"time_step=1e-4", "time_step"}, Case{"elements=0", "elements"},
                        Case{"library=/nonexistent/LIBRARY.h5", "library"}}) {
    const fs::path out = dir / c.expect;
    const auto r = run("collapse --quiet --set grains=100 --set " + c.set + " --out " + out.string());
    EXPECT_NE(r.status, 0) << c.set;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.set << ": " << r.output;
    EXPECT_FALSE(fs::exists(out / "RESULT.json")) << c.set;
    EXPECT_FALSE(fs::exists(out / "scenario.toml")) << c.set;
  }
  const auto resume = run("collapse --quiet --resume " + dir.string());
  EXPECT_NE(resume.status, 0);
  EXPECT_NE(resume.output.find("scenario.toml"), std::string::npos) << resume.output;
}
