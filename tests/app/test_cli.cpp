// The regolith tool as a user runs it: the example scenario runs and writes its
// final state; bad input exits nonzero with a message and writes nothing; the
// demo runs on a small built-in column.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("regolith-cli-" + std::to_string(std::rand()) + ".log");
  const std::string cmd = std::string(REGOLITH_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

std::size_t lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("regolith-cli-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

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

TEST(Cli, DemoRunsAndReportsTheHeap) {
  const fs::path dir = scratch("demo");
  const auto r = run("demo --quiet --spheres 40 --clumps 10 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("gate removed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mean slope"), std::string::npos) << r.output;
  EXPECT_EQ(lines(dir / "final_state.csv"), 1u + 40u + 10u * 2u + 5u);  // 40 spheres, 5 two- and 5 three-sphere clumps
}
