# impctl::robot_files: a robot model from the name a user gives (URDF, MJCF, the paper's arm)
add_library(impctl_robot_files src/load_robot.cpp src/robot_query.cpp)
add_library(impctl::robot_files ALIAS impctl_robot_files)
target_include_directories(impctl_robot_files PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(impctl_robot_files PROPERTIES EXPORT_NAME robot_files)
target_link_libraries(impctl_robot_files PUBLIC impctl::core PRIVATE impctl::kdl impctl::mujoco $<BUILD_INTERFACE:impctl_warnings>)
