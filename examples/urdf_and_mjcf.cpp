// One arm from two files: the Panda's URDF through Orocos KDL and its MJCF through MuJoCo, the
// same RobotModel interface, their joint-space inertia H and bias h compared at a configuration.
// It links impctl::kdl and impctl::mujoco (find_package(impctl ... COMPONENTS kdl mujoco)).
//   build/release/examples/urdf_and_mjcf [models/panda.urdf models/panda.xml]
#include <cstdio>
#include <string>

#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"

int main(int argc, char** argv) {
  using namespace impctl;
  const std::string urdf = argc > 2 ? argv[1] : "models/panda.urdf";
  const std::string mjcf = argc > 2 ? argv[2] : "models/panda.xml";
  kdl::KdlLoadOptions k;
  k.tip_link = "panda_link8";
  mujoco::MujocoLoadOptions m;
  m.site = "panda_link8";
  m.gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);
  const kdl::KdlLoadResult a = kdl::load_urdf(urdf, k);
  const mujoco::MujocoLoadResult b = mujoco::load_mjcf(mjcf, m);
  for (const auto* errors : {&a.errors, &b.errors}) {
    for (const auto& e : *errors) std::fprintf(stderr, "%s\n", e.message().c_str());
  }
  if (!a.ok() || !b.ok()) return 2;

  const int n = a.model->joint_count();
  JointVector q(n), qdot(n);
  for (int i = 0; i < n; ++i) {
    q(i) = 0.1 * (i + 1);        // rad, inside every joint's range
    qdot(i) = 0.2 - 0.05 * i;    // rad/s
  }
  RobotData da = a.model->make_data(), db = b.model->make_data();
  a.model->compute(q, qdot, da);
  b.model->compute(q, qdot, db);
  std::printf("%s: %d joints (KDL), %d joints (MuJoCo)\n", urdf.c_str(), n, b.model->joint_count());
  std::printf("max |H_KDL - H_MuJoCo| = %.1e kg m^2, max |h_KDL - h_MuJoCo| = %.1e N m\n",
              (da.H - db.H).cwiseAbs().maxCoeff(), (da.h - db.h).cwiseAbs().maxCoeff());
  std::printf("max |p_KDL - p_MuJoCo| = %.1e m\n", (da.X_WE.translation() - db.X_WE.translation()).cwiseAbs().maxCoeff());
  return 0;
}
