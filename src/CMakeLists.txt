configure_file(${PROJECT_SOURCE_DIR}/include/impctl/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/impctl/version.hpp @ONLY)

add_library(impctl_core
  analysis1d/params.cpp
  analysis1d/closed_loop.cpp
  analysis1d/eigen_analysis.cpp
  analysis1d/closed_forms.cpp
  analysis1d/robustness.cpp
  analysis1d/accuracy.cpp
  analysis1d/sweep.cpp
  analysis1d/analysis.cpp
  param_error.cpp
  numeric/discretize.cpp
  control/damped_inverse.cpp
  control/db_ic.cpp
  control/force_torque_sensor.cpp
  control/guarded_controller.cpp
  control/impedance_model.cpp
  control/inner_loop.cpp
  control/make_method.cpp
  control/owned_controller.cpp
  control/joint_reference.cpp
  control/null_space.cpp
  control/reference_tracking.cpp
  robot/inverse_kinematics.cpp
  robot/joint_info.cpp
  robot/model_file.cpp
  robot/payload.cpp
  robot/planar_two_link.cpp
  robot/planar_two_link_model.cpp
  robot/robot_model_wrapper.cpp
  robot/task_axes.cpp
  robot/task_space_inertia.cpp
  sim/builtin_plant.cpp
  sim/run_metrics.cpp
  sim/simulation.cpp
  sim/wall_slide_trajectory.cpp
  sim/robot_scenario.cpp
  # last, in a unity batch of their own: the batches above keep the composition they were
  # measured with (docs/performance.md)
  analysis1d/polynomial_family.cpp
  analysis1d/sampled_loop.cpp
  analysis1d/robust_box.cpp
  analysis1d/tuner.cpp
  analysis1d/arm_tuning.cpp
  analysis1d/contact_tuning.cpp
  robot/scaled_dynamics.cpp
  sim/ideal_impedance.cpp
  sim/initial_scenario.cpp
  build_flags.cpp
)
add_library(impctl::core ALIAS impctl_core)
target_include_directories(impctl_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(impctl_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:impctl_warnings>)
set_target_properties(impctl_core PROPERTIES EXPORT_NAME core)
# Eigen evaluates a product coefficient by coefficient when every size of it is below this, and by
# its cache-blocked GEMM/GEMV kernels otherwise. Its default, 8, sends every product with a joint
# matrix (capacity kMaxJoints = 12, joint_space.hpp) to the kernels, which for the few joints of
# an arm cost more than they save. 13: no product of impctl's types uses them (measured,
# docs/performance.md: the sanitizer build's longest tests a quarter faster). PUBLIC, so that
# every translation unit that instantiates a product of these types makes the same choice.
target_compile_definitions(impctl_core PUBLIC EIGEN_CACHEFRIENDLY_PRODUCT_THRESHOLD=13)
