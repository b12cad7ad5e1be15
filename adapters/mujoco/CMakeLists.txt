# impctl::mujoco: MJCF robot models through MuJoCo (Debian: libmujoco-dev, 2.2.2).
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which no -dev package of that
# release installs; the header and the library are found directly instead.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)

find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

add_library(impctl_mujoco src/mjcf_compat.cpp src/mujoco_robot_model.cpp src/mujoco_plant.cpp src/scenario_plant.cpp src/mujoco_messages.cpp)
add_library(impctl::mujoco ALIAS impctl_mujoco)
target_include_directories(impctl_mujoco PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(impctl_mujoco PROPERTIES EXPORT_NAME mujoco)
target_include_directories(impctl_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(impctl_mujoco PUBLIC impctl::core PRIVATE ${MUJOCO_LIBRARY} ${TINYXML2_LIBRARY} $<BUILD_INTERFACE:impctl_warnings>)
