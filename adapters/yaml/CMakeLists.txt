find_package(yaml-cpp 0.7 REQUIRED)

add_library(impctl_yaml
  src/analysis_config.cpp
  src/overrides.cpp
  src/yaml_util.cpp
  src/scenario_config.cpp
  src/parameters_doc.cpp
  src/scenario_sweep.cpp
  src/sweep_points.cpp
  src/scenario_tuning.cpp
  src/initial_scenario_file.cpp
)
find_package(Threads REQUIRED)
add_library(impctl::yaml ALIAS impctl_yaml)
target_include_directories(impctl_yaml PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(impctl_yaml PROPERTIES EXPORT_NAME yaml)
target_link_libraries(impctl_yaml PUBLIC impctl::core Threads::Threads PRIVATE impctl::robot_files yaml-cpp $<BUILD_INTERFACE:impctl_warnings>)
# the two scenario loaders keep their own key tables under the same private names (Ctx, Field,
# fields()): each its own translation unit in a unity build
set_source_files_properties(src/scenario_config.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
