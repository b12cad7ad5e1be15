find_package(CLI11 REQUIRED)

add_executable(impctl
  main.cpp
  analyze_command.cpp
  paper_command.cpp
  simulate_command.cpp
  robot_command.cpp
  output.cpp
)
target_link_libraries(impctl PRIVATE impctl::core impctl::yaml impctl::json impctl::robot_files CLI11::CLI11 impctl_warnings)
