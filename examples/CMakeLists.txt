# The examples: part of impctl's own build, or a project of their own against an installed impctl
# (cmake -S /usr/share/impctl/examples -B build; tests/tools/test-install.sh builds them so).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(impctl_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(impctl 0.2 CONFIG REQUIRED COMPONENTS core kdl mujoco)
  # the warnings impctl builds itself with; GCC 12's two false positives on std::string and
  # Eigen's fixed-capacity vectors are off, as in impctl's own CMakeLists.txt
  add_library(impctl_warnings INTERFACE)
  target_compile_options(impctl_warnings INTERFACE -Wall -Wextra -Werror
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict -Wno-stringop-overflow>)
endif()

foreach(example analyze_my_plant simulate_contact guarded_loop)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE impctl::core impctl_warnings)
endforeach()
# a 1 kHz real-time loop on its own thread (clock_nanosleep, mlockall, SCHED_FIFO)
find_package(Threads REQUIRED)
add_executable(rt_loop rt_loop.cpp)
target_link_libraries(rt_loop PRIVATE impctl::core Threads::Threads impctl_warnings)
# the adapters: an arm from a URDF (KDL) and from an MJCF (MuJoCo)
add_executable(urdf_and_mjcf urdf_and_mjcf.cpp)
target_link_libraries(urdf_and_mjcf PRIVATE impctl::kdl impctl::mujoco impctl_warnings)
