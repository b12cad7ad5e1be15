# impctl::kdl: URDF robot models through Orocos KDL (Debian: liborocos-kdl-dev, libkdl-parser-dev,
# liburdfdom-dev). kdl_parser ships a catkin-style config; its header and library are found directly.
find_package(orocos_kdl 1.5 REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(URDFDOM_INCLUDE_DIR urdf_parser/urdf_parser.h REQUIRED)
find_library(URDFDOM_MODEL_LIBRARY urdfdom_model REQUIRED)

find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)  # the inertials urdfdom drops (kdl_robot_model.cpp)

add_library(impctl_kdl src/kdl_robot_model.cpp)
add_library(impctl::kdl ALIAS impctl_kdl)
target_include_directories(impctl_kdl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(impctl_kdl PROPERTIES EXPORT_NAME kdl)
target_include_directories(impctl_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${KDL_PARSER_INCLUDE_DIR} ${URDFDOM_INCLUDE_DIR})
target_link_libraries(impctl_kdl PUBLIC impctl::core PRIVATE ${orocos_kdl_LIBRARIES} ${KDL_PARSER_LIBRARY}
                      ${URDFDOM_MODEL_LIBRARY} ${TINYXML2_LIBRARY} $<BUILD_INTERFACE:impctl_warnings>)
