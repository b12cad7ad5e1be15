find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_executable(impctl
  main.cpp
  analyze_command.cpp
  paper_command.cpp
  simulate_command.cpp
  output.cpp
)
target_link_libraries(impctl PRIVATE impctl::core impctl::yaml CLI11::CLI11 nlohmann_json::nlohmann_json impctl_warnings)
