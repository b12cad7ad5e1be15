find_package(CLI11 REQUIRED)

add_executable(impctl
  main.cpp
  analyze_command.cpp
  paper_command.cpp
  simulate_command.cpp
  robot_command.cpp
  output.cpp
  output_file.cpp
  plants.cpp
  run_control.cpp
  sweep_command.cpp
)
target_link_libraries(impctl PRIVATE impctl::core impctl::yaml impctl::json impctl::robot_files impctl::mujoco CLI11::CLI11 impctl_warnings)
