find_package(nlohmann_json 3.10 REQUIRED)

add_library(impctl_json
  src/analysis_json.cpp
  src/paper_json.cpp
  src/scene_json.cpp
  src/simulate_json.cpp
  src/robot_json.cpp
  src/tune_json.cpp
)
add_library(impctl::json ALIAS impctl_json)
target_include_directories(impctl_json PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(impctl_json PROPERTIES EXPORT_NAME json)
target_link_libraries(impctl_json PUBLIC impctl::core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:impctl_warnings>)
