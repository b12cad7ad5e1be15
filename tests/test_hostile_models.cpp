// Hostile robot model files: malformed, truncated or hostile URDFs and MJCFs are errors that name
// what is wrong, never a crash, a hang or an exception (issue 13; docs/reliability.md).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>

#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/robot/model_file.hpp"

namespace impctl {
namespace {

namespace fs = std::filesystem;

std::string shipped(const std::string& name) {
  std::ifstream in(std::string(IMPCTL_SOURCE_DIR) + "/models/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class HostileModels : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("impctl_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // every error of a load, one per line
  template <typename Result>
  static std::string messages(const Result& r) {
    std::string s;
    for (const auto& e : r.errors) s += e.message() + "\n";
    return s;
  }
  template <typename Load>
  void expect_refused(const std::string& what, Load load, const std::string& expected) const {
    const auto start = std::chrono::steady_clock::now();
    const auto r = load();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(r.ok()) << what;
    EXPECT_NE(messages(r).find(expected), std::string::npos) << what << ":\n" << messages(r);
    EXPECT_LT(seconds, 10.0) << what << ": a bound, not a benchmark (refused, not parsed for long)";
  }
  fs::path dir_;
};

TEST_F(HostileModels, UrdfsThatAreErrorsNamingWhatIsWrong) {
  const std::string good = shipped("two_link.urdf");
  kdl::KdlLoadOptions o;
  o.tip_link = "tip";
  const auto urdf = [&](const std::string& path) { return [=] { return kdl::load_urdf(path, o, "robot."); }; };
  ASSERT_TRUE(kdl::load_urdf(file("good.urdf", good), o).ok());

  expect_refused("truncated", urdf(file("truncated.urdf", good.substr(0, good.size() / 2))), "robot.model");
  // a cycle: link1 is also link2's child
  std::string cycle = good;
  cycle.replace(cycle.find("<link name=\"tip\"/>"), 18,
                "<link name=\"tip\"/><joint name=\"back\" type=\"fixed\"><parent link=\"link2\"/><child link=\"link1\"/></joint>");
  expect_refused("a cycle", urdf(file("cycle.urdf", cycle)), "robot.model");
  // missing joints: three links and nothing joining them (three roots)
  expect_refused("no joints", urdf(file("nojoints.urdf", "<robot name='x'><link name='a'/><link name='b'/><link name='tip'/></robot>")),
                 "robot.model");
  std::string nan_mass = good;
  nan_mass.replace(nan_mass.find("<mass value=\"9\"/>"), 17, "<mass value=\"nan\"/>");
  // urdfdom drops an inertial it cannot read (a massless link, only logged): refused
  expect_refused("NaN mass", urdf(file("nan.urdf", nan_mass)), "link 'link2' of");
  expect_refused("NaN mass", urdf(file("nan.urdf", nan_mass)), "its <inertial> must be readable");
  std::string negative_mass = good;
  negative_mass.replace(negative_mass.find("<mass value=\"9\"/>"), 17, "<mass value=\"-9\"/>");
  expect_refused("negative mass", urdf(file("negativemass.urdf", negative_mass)), "must be a finite number >= 0 [kg]");
  std::string negative = good;
  negative.replace(negative.find("ixx=\"0.0875\""), 12, "ixx=\"-5\"");
  expect_refused("negative inertia", urdf(file("negative.urdf", negative)), "must be positive semi-definite");
  std::string nan_origin = good;
  nan_origin.replace(nan_origin.find("xyz=\"0.4 0 0\""), 13, "xyz=\"nan 0 0\"");
  expect_refused("NaN origin", urdf(file("nanorigin.urdf", nan_origin)), "must be a readable URDF");
  std::string inf_origin = good;
  inf_origin.replace(inf_origin.find("xyz=\"0.4 0 0\""), 13, "xyz=\"inf 0 0\"");
  expect_refused("infinite origin", urdf(file("inforigin.urdf", inf_origin)), "robot.model");
  // a chain of a million links (about 100 MB): refused by its size, read no further than 16 MiB
  {
    const fs::path p = dir_ / "million.urdf";
    std::ofstream out(p, std::ios::binary);
    out << "<robot name='long'><link name='l0'/>";
    for (int i = 1; i <= 1000000; ++i) {
      out << "<link name='l" << i << "'/><joint name='j" << i << "' type='fixed'><parent link='l" << i - 1
          << "'/><child link='l" << i << "'/></joint>";
    }
    out << "</robot>";
  }
  o.tip_link = "l1000000";
  expect_refused("a million links", urdf((dir_ / "million.urdf").string()), "must be at most 16777216 bytes");
  // 5000 links, within the size: refused by their count before urdfdom and KDL's recursion see them
  std::string many = "<robot name='many'><link name='l0'/>";
  for (int i = 1; i <= 5000; ++i) {
    many += "<link name='l" + std::to_string(i) + "'/><joint name='j" + std::to_string(i) +
            "' type='fixed'><parent link='l" + std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) + "'/></joint>";
  }
  many += "</robot>";
  o.tip_link = "l5000";
  expect_refused("5000 links", urdf(file("many.urdf", many)), "has 5001 links; impctl reads at most 1000");
  expect_refused("a device", urdf("/dev/zero"), "robot.model = /dev/zero: must be a regular file");
  // no tip, or one the file does not have: the error names the file's leaf links to choose from
  o.tip_link = "";
  expect_refused("no tip", urdf(file("good.urdf", good)), "must name the end-effector link of");
  expect_refused("no tip", urdf(file("good.urdf", good)), "(its leaf links: tip)");
  o.tip_link = "link9";
  expect_refused("a tip not in the file", urdf(file("good.urdf", good)), "link9: must name a link of");
  expect_refused("a tip not in the file", urdf(file("good.urdf", good)), "(its leaf links: tip)");
  // a xacro file saved as .urdf: said to be one, not "must name a link" (its links are in macros)
  o.tip_link = "tip";
  std::string xacro = good;
  xacro.replace(xacro.find("<link name=\"tip\"/>"), 18, "<xacro:property name=\"l2\" value=\"0.3\"/><link name=\"tip\"/>");
  expect_refused("a xacro file", urdf(file("arm.urdf", xacro)), "is a xacro file");
  std::string expression = good;
  expression.replace(expression.find("xyz=\"0.4 0 0\""), 13, "xyz=\"${l1} 0 0\"");
  expect_refused("a xacro expression", urdf(file("expr.urdf", expression)), "expand it first, `xacro FILE > arm.urdf`");
}

TEST_F(HostileModels, MjcfsThatAreErrorsNamingWhatIsWrong) {
  const std::string good = shipped("two_link.xml");
  mujoco::MujocoLoadOptions o;
  o.site = "tip";
  const auto mjcf = [&](const std::string& path) { return [=] { return mujoco::load_mjcf(path, o, "robot."); }; };
  ASSERT_TRUE(mujoco::load_mjcf(file("good.xml", good), o).ok());

  expect_refused("truncated", mjcf(file("truncated.xml", good.substr(0, good.size() / 2))), "must be well-formed XML");
  // an include of itself, and a pair that include each other
  std::string self = good;
  self.replace(self.find("<worldbody>"), 11, "<include file=\"self.xml\"/><worldbody>");
  expect_refused("includes itself", mjcf(file("self.xml", self)), "includes itself ('self.xml'");
  std::string a = good;
  a.replace(a.find("<worldbody>"), 11, "<include file=\"b.xml\"/><worldbody>");
  file("b.xml", "<mujoco><include file=\"a.xml\"/></mujoco>");
  expect_refused("a and b include each other", mjcf(file("a.xml", a)), "includes itself ('a.xml'");
  std::string nan_mass = good;
  nan_mass.replace(nan_mass.find("mass=\"9\""), 8, "mass=\"nan\"");
  expect_refused("NaN mass", mjcf(file("nan.xml", nan_mass)), "robot.model");
  std::string negative = good;
  negative.replace(negative.find("mass=\"9\""), 8, "mass=\"-9\"");
  expect_refused("negative mass", mjcf(file("negative.xml", negative)), "robot.model");
  // a million nested bodies would overflow MuJoCo's recursive parser: refused by size, and
  // 5000 by their count, before MuJoCo reads them
  {
    const fs::path p = dir_ / "million.xml";
    std::ofstream out(p, std::ios::binary);
    out << "<mujoco><worldbody>";
    for (int i = 0; i < 1000000; ++i) out << "<body><joint/><geom size='0.1'/>";
    for (int i = 0; i < 1000000; ++i) out << "</body>";
    out << "</worldbody></mujoco>";
  }
  expect_refused("a million bodies", mjcf((dir_ / "million.xml").string()), "must be at most 16777216 bytes");
  std::string deep = "<mujoco><worldbody>";
  for (int i = 0; i < 5000; ++i) deep += "<body><geom size='0.1'/>";
  for (int i = 0; i < 5000; ++i) deep += "</body>";
  deep += "</worldbody></mujoco>";
  expect_refused("5000 nested bodies", mjcf(file("deep.xml", deep)), "has more than 1000 bodies");
  expect_refused("a device", mjcf("/dev/zero"), "robot.model = /dev/zero: must be a regular file");
  // an include of a pipe that never answers (a FIFO of the test's own, no writer: opened for
  // reading it would block for ever): refused, not read. Not /dev/stdin, which is whatever the
  // test runner was started with (a regular file under `ctest < file`, read and accepted)
  const fs::path fifo = dir_ / "never.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << fifo;
  std::string fifo_include = good;
  fifo_include.replace(fifo_include.find("<worldbody>"), 11, "<include file=\"" + fifo.string() + "\"/><worldbody>");
  expect_refused("an include of a FIFO", mjcf(file("fifo.xml", fifo_include)), "must be a regular file");
  // the model itself a FIFO: refused by the same check
  expect_refused("a FIFO", mjcf(fifo.string()), "must be a regular file");
}

}  // namespace
}  // namespace impctl
