// The regolith tool as a user runs it: the example scenario runs and writes its
// final state; bad input exits nonzero with a message and writes nothing; the
// demo runs the whole chain on a small built-in phantom.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace regolith::test;

TEST(Cli, ExampleScenarioRunsAndWritesTheFinalState) {
  const fs::path out = scratch("example") / "final.csv";
  const auto r =
      run(std::string("run ") + REGOLITH_EXAMPLES +
          "/run/column.toml --quiet --threads 2 --set duration=0.005 --set output.final_state=" + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(out)) << r.output;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "id,x,y,z,radius,vx,vy,vz,wx,wy,wz");
  EXPECT_EQ(lines(out), 1u + 64u);  // the example's 64 spheres
}

TEST(Cli, BadInputExitsNonzeroNamingTheKeyAndWritesNothing) {
  const fs::path out = scratch("bad") / "final.csv";
  const std::string base =
      std::string("run ") + REGOLITH_EXAMPLES + "/run/column.toml --quiet --set output.final_state=" + out.string();
  for (const std::string bad : {"contact.kn=-5", "contact.kk=1", "time_step=1e-3", "particles.file=missing.csv"}) {
    const auto r = run(base + " --set " + bad);
    EXPECT_NE(r.status, 0) << bad;
    const std::string key = bad.substr(0, bad.find('='));
    EXPECT_NE(r.output.find(key == "particles.file" ? "missing.csv" : key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  const auto unstable = run(base + " --set time_step=1e-3");
  EXPECT_NE(unstable.output.find("stability limit"), std::string::npos) << unstable.output;
}

TEST(Cli, DemoRunsTheWholeChainAndPrintsTheTable) {
  const fs::path dir = scratch("demo");
  const auto r = run("demo --quiet --phantom-size 96 --sphere-grains 60 --clump-grains 30 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("slope angle at rest"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("40.1 (FJS-1)"), std::string::npos) << r.output;
  for (const char* f : {"GRAINS.h5", "LIBRARY_K1.h5", "LIBRARY_K10.h5", "collapse-spheres/RESULT.json",
                        "collapse-clumps/RESULT.json", "collapse-clumps/heap.png", "collapse-clumps/snapshots.xdmf"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(lines(dir / "collapse-spheres/final_state.csv"), 1u + 60u);
  EXPECT_EQ(lines(dir / "collapse-clumps/final_state.csv"), 1u + 30u * 10u);
}

TEST(Cli, PhantomThenSegmentWritesGrainsLabelsReportAndPlots) {
  const fs::path dir = scratch("segment");
  const std::string ct = (dir / "ct.mhd").string();
  auto r = run("phantom --quiet --size 64 --diameter 12 --voxel-size 1e-5 --out " + ct + " --truth " +
               (dir / "truth.mhd").string());
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("segment " + ct + " --out " + (dir / "grains.h5").string() + " --labels " + (dir / "labels.tif").string() +
          " --json " + (dir / "report.json").string() + " --plots " + (dir / "plots").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("vessel found"), std::string::npos) << r.output;
  for (const char* f :
       {"grains.h5", "labels.tif", "report.json", "plots/histogram.png", "plots/grain_size.png", "plots/zingg.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "report.json");
  std::stringstream text;
  text << in.rdbuf();
  for (const char* key : {"\"valley\"", "\"otsu\"", "\"grains_found\"", "\"phantoms_removed\"", "\"d50_m\"",
                          "\"b_over_a\"", "\"c_over_b\"", "\"zingg\"", "\"wall_s\""})
    EXPECT_NE(text.str().find(key), std::string::npos) << key;
}

TEST(Cli, SegmentRefusesBadVolumesAndWritesNothing) {
  const fs::path dir = scratch("segment-bad");
  const fs::path out = dir / "grains.h5";
  std::ofstream(dir / "garbage.tif") << "this is not a TIFF file at all";
  {
    std::ofstream h(dir / "short.mhd");
    h << "ObjectType = Image\nNDims = 3\nDimSize = 10 10 10\nElementType = MET_UCHAR\nElementSpacing = 0.001 0.001 "
         "0.001\nElementDataFile = short.raw\n";
    std::ofstream(dir / "short.raw") << std::string(500, 'x');  // 1000 bytes expected
  }
  for (const std::string volume : {"garbage.tif", "short.mhd", "missing.mhd", "nothing.xyz"}) {
    const auto r = run("segment " + (dir / volume).string() + " --out " + out.string());
    EXPECT_EQ(r.status, 1) << volume << ": " << r.output;
    EXPECT_NE(r.output.find(volume), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << volume;
  }
  // A constant volume: no two phases, no threshold.
  {
    std::ofstream h(dir / "flat.mhd");
    h << "ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementType = MET_UCHAR\nElementSpacing = 0.001 0.001 "
         "0.001\nElementDataFile = flat.raw\n";
    std::ofstream(dir / "flat.raw") << std::string(512, 'x');
  }
  const auto flat = run("segment " + (dir / "flat.mhd").string() + " --out " + out.string());
  EXPECT_EQ(flat.status, 1) << flat.output;
  EXPECT_NE(flat.output.find("single gray level"), std::string::npos) << flat.output;
  EXPECT_FALSE(fs::exists(out));
}
