find_package(CLI11 REQUIRED)

# the command line as a library (run_cli, cli.hpp): the program and the command-line fuzz target
add_library(impctl_app STATIC
  cli.cpp
  analyze_command.cpp
  paper_command.cpp
  simulate_command.cpp
  robot_command.cpp
  init_command.cpp
  output.cpp
  output_file.cpp
  plants.cpp
  run_control.cpp
  sweep_command.cpp
  tune_command.cpp
  tune_scenario.cpp
)
target_include_directories(impctl_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(impctl_app PUBLIC impctl::core impctl::yaml impctl::json impctl::robot_files impctl::mujoco CLI11::CLI11
                      PRIVATE impctl_warnings)
add_executable(impctl main.cpp)
target_link_libraries(impctl PRIVATE impctl_app impctl_warnings)
