// The run-scenario parser: every documented key reaches the parameters,
// overrides replace file values, and bad input names the file and the key.
#include "engine/particle_csv.hpp"
#include "engine/run_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;
using namespace regolith;

namespace {

class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("regolith-scenario-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write("spheres.csv",
          "x,y,z,radius,vx,vy,vz,wx,wy,wz\n1e-4,1e-4,1e-4,5e-5,0.1,0,0,0,0,3\n"
          "3e-4,1e-4,1e-4,4e-5,0,0,0,0,0,0\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string error_of(const std::string& toml, const std::vector<std::string>& overrides = {}) {
    try {
      load_run_scenario(write("s.toml", toml), overrides);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const char* kMinimal = "time_step = 1e-6\nduration = 1e-3\n[particles]\nfile = \"spheres.csv\"\n";

}  // namespace

TEST_F(ScenarioTest, EveryKeyReachesTheParameters) {
  const auto s = load_run_scenario(write("s.toml", R"(
time_step = 2e-6
duration = 0.5
gravity = [0, 0, -1.62]
density = 3100
[contact]
model = "linear"
kn = 20
kt = 5
cn = 2e-5
ct = 1e-5
friction_deg = 30
[neighbor]
skin = 3e-6
[particles]
file = "spheres.csv"
[[boundary]]
type = "plane"
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 2]
[[boundary]]
type = "plate"
point = [1e-3, 0, 0]
normal = [-1, 0, 0]
lo = [1e-3, 0, 0]
hi = [1e-3, 1, 1]
remove_at = 0.1
[periodic]
y = [0, 4e-4]
[output]
final_state = "out/final.csv"
)"),
                                   {});
  EXPECT_EQ(s.params.time_step, 2e-6);
  EXPECT_EQ(s.duration, 0.5);
  EXPECT_EQ(s.params.gravity, Vec3(0, 0, -1.62));
  EXPECT_EQ(s.density, 3100);
  EXPECT_EQ(s.params.contact.kn, 20);
  EXPECT_EQ(s.params.contact.kt, 5);
  EXPECT_EQ(s.params.contact.cn, 2e-5);
  EXPECT_EQ(s.params.contact.ct, 1e-5);
  EXPECT_NEAR(s.params.contact.friction, std::tan(30.0 * std::numbers::pi / 180.0), 1e-15);
  EXPECT_EQ(s.params.skin, 3e-6);
  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].name, "floor");
  EXPECT_FALSE(s.walls[0].bounded());
  EXPECT_TRUE(s.walls[1].bounded());
  EXPECT_EQ(s.walls[1].remove_at, 0.1);
  ASSERT_EQ(s.periodic.size(), 1u);
  EXPECT_EQ(s.periodic[0].axis, 1);
  EXPECT_EQ(s.periodic[0].hi, 4e-4);
  EXPECT_EQ(s.particles, dir_ / "spheres.csv");
  EXPECT_EQ(s.final_state, dir_ / "out/final.csv");
}

TEST_F(ScenarioTest, OverridesReplaceFileValuesAndAddressArrayEntries) {
  const std::string toml =
      std::string(kMinimal) + "[[boundary]]\ntype = \"plane\"\npoint = [0,0,0]\nnormal = [0,0,1]\nremove_at = 1.0\n";
  const auto s = load_run_scenario(
      write("s.toml", toml),
      {"contact.kn=42", "gravity=[0,0,-1.62]", "boundary.0.remove_at=0.25", "output.final_state=result.csv"});
  EXPECT_EQ(s.params.contact.kn, 42);
  EXPECT_EQ(s.params.gravity.z(), -1.62);
  EXPECT_EQ(s.walls.at(0).remove_at, 0.25);
  EXPECT_EQ(s.final_state, dir_ / "result.csv");
}

TEST_F(ScenarioTest, UnknownKeysAreNamed) {
  EXPECT_NE(error_of(std::string(kMinimal) + "[contact]\nkk = 3\n").find("contact.kk"), std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "timestep = 3\n").find("timestep"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"contact.stiffness=3"}).find("contact.stiffness"), std::string::npos);
  const std::string plane_with_lo =
      std::string(kMinimal) + "[[boundary]]\ntype = \"plane\"\npoint = [0,0,0]\nnormal = [0,0,1]\nlo = [0,0,0]\n";
  EXPECT_NE(error_of(plane_with_lo).find("boundary.0.lo"), std::string::npos);
}

TEST_F(ScenarioTest, BadValuesNameTheFileAndTheKey) {
  const std::string e = error_of(kMinimal, {"contact.kn=-1"});
  EXPECT_NE(e.find("s.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("contact.kn"), std::string::npos) << e;
  EXPECT_NE(error_of(kMinimal, {"gravity=[0,1]"}).find("gravity"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"contact.friction_deg=95"}).find("contact.friction_deg"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"periodic.x=[1,0]"}).find("periodic.x"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {"contact.model=\"hertz\""}).find("contact.model"), std::string::npos);
  EXPECT_NE(error_of("duration = 1\n[particles]\nfile = \"spheres.csv\"\n").find("time_step"), std::string::npos);
  EXPECT_NE(error_of("time_step = [1\n").find("s.toml:"), std::string::npos);  // TOML syntax error with a line
}

TEST_F(ScenarioTest, SphereCsvErrorsNameFileAndLine) {
  auto error_of_csv = [&](const std::string& text) -> std::string {
    try {
      read_sphere_csv(write("p.csv", text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of_csv("x,y,z,radius,vx,vy\n1,1,1,1,0,0\n").find("'vz'"), std::string::npos);
  EXPECT_NE(error_of_csv("x,y,z,radius,vx,vy,vz,q\n").find("'q'"), std::string::npos);
  const std::string bad_number = error_of_csv("x,y,z,radius,vx,vy,vz\n1,1,1,1,0,0,0\n1,1,1,abc,0,0,0\n");
  EXPECT_NE(bad_number.find("p.csv:3"), std::string::npos) << bad_number;
  EXPECT_NE(bad_number.find("radius"), std::string::npos) << bad_number;
  EXPECT_NE(error_of_csv("x,y,z,radius,vx,vy,vz\n1,1,1,-1,0,0,0\n").find("radius"), std::string::npos);
  EXPECT_NE(error_of_csv("x,y,z,radius,vx,vy,vz\n1,1,1\n").find("fields"), std::string::npos);
  EXPECT_NE(error_of_csv("x,y,z,radius,vx,vy,vz\n").find("no particles"), std::string::npos);
  const auto ok = read_sphere_csv(write("p.csv", "vx,vy,vz,radius,z,y,x\n# a comment\n1,2,3,4,5,6,7\n"));
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].position, Vec3(7, 6, 5));
  EXPECT_EQ(ok[0].velocity, Vec3(1, 2, 3));
  EXPECT_EQ(ok[0].radius, 4);
}

TEST_F(ScenarioTest, BuildsOneSphereClumpPerRowWithItsVelocity) {
  const auto s = load_run_scenario(write("s.toml", kMinimal), {});
  Simulation sim = build_run_simulation(s);
  ASSERT_EQ(sim.clumps().size(), 2u);
  EXPECT_EQ(sim.clumps().velocity[0], Vec3(0.1, 0, 0));
  EXPECT_EQ(sim.clumps().angular_velocity[0], Vec3(0, 0, 3));
  EXPECT_DOUBLE_EQ(sim.clumps().mass[1], 2700.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(4e-5, 3));
}
