find_package(nlohmann_json 3.10 REQUIRED)

add_library(impctl_json
  src/analysis_json.cpp
  src/paper_json.cpp
  src/scene_json.cpp
  src/robot_json.cpp
  src/tune_json.cpp
)
add_library(impctl::json ALIAS impctl_json)
target_include_directories(impctl_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(impctl_json PUBLIC impctl::core nlohmann_json::nlohmann_json PRIVATE impctl_warnings)
