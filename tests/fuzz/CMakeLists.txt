# Fuzz targets (libFuzzer) and their corpus replay.
#   Always: impctl_fuzz_replay_<target>, the target's code with a plain main() that runs every
#   file of tests/fuzz/corpus/<target>/ (in the sanitizer build too): ctest fuzz.replay.<target>.
#   The three controller targets share one replay program, impctl_fuzz_replay_controller, the
#   method named by the environment's IMPCTL_FUZZ_METHOD (one compile, not three).
#   urdf and mjcf: the robot-model loaders (fuzz_model.cpp) on arbitrary text; cli: the command
#   line through run_cli (fuzz_cli.cpp), run from the source tree.
#   The controller targets also replay on the Panda (models/panda.xml through MuJoCo), in the
#   release build: ctest fuzz.replay.<target>.panda, the robot given by IMPCTL_FUZZ_ROBOT
#   (fuzz_controller.cpp).
#   With IMPCTL_FUZZ=ON (Clang only; `make fuzz`): impctl_fuzz_<target>, the libFuzzer binaries.
set(_fuzz_targets config db pb im urdf mjcf cli)

function(impctl_fuzz_sources target out)
  if(target STREQUAL "config")
    set(${out} fuzz_config.cpp PARENT_SCOPE)
  elseif(target STREQUAL "urdf" OR target STREQUAL "mjcf")
    set(${out} fuzz_model.cpp PARENT_SCOPE)
  elseif(target STREQUAL "cli")
    set(${out} fuzz_cli.cpp PARENT_SCOPE)
  else()
    set(${out} fuzz_controller.cpp PARENT_SCOPE)
  endif()
endfunction()

function(impctl_fuzz_setup exe target)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE impctl::core impctl::yaml impctl::robot_files impctl_warnings)
  if(target STREQUAL "db")
    target_compile_definitions(${exe} PRIVATE IMPCTL_FUZZ_METHOD=0)
  elseif(target STREQUAL "pb")
    target_compile_definitions(${exe} PRIVATE IMPCTL_FUZZ_METHOD=1)
  elseif(target STREQUAL "im")
    target_compile_definitions(${exe} PRIVATE IMPCTL_FUZZ_METHOD=2)
  elseif(target STREQUAL "urdf")
    target_compile_definitions(${exe} PRIVATE IMPCTL_FUZZ_FORMAT=0)
    target_link_libraries(${exe} PRIVATE impctl::kdl)
  elseif(target STREQUAL "mjcf")
    target_compile_definitions(${exe} PRIVATE IMPCTL_FUZZ_FORMAT=1)
    target_link_libraries(${exe} PRIVATE impctl::mujoco)
  elseif(target STREQUAL "cli")
    target_link_libraries(${exe} PRIVATE impctl_app)
  endif()
endfunction()

add_executable(impctl_fuzz_replay_controller fuzz_controller.cpp replay_main.cpp)
impctl_fuzz_setup(impctl_fuzz_replay_controller controller)
impctl_test_program(impctl_fuzz_replay_controller impctl_core impctl_yaml impctl_robot_files impctl_kdl impctl_mujoco)
foreach(t IN LISTS _fuzz_targets)
  if(t MATCHES "^(db|pb|im)$")
    set(_replay impctl_fuzz_replay_controller)
    set(_method "IMPCTL_FUZZ_METHOD=${t}")
  else()
    impctl_fuzz_sources(${t} _src)
    add_executable(impctl_fuzz_replay_${t} ${_src} replay_main.cpp)
    impctl_fuzz_setup(impctl_fuzz_replay_${t} ${t})
    # the replay's own code is test code (../CMakeLists.txt); the libFuzzer targets below are not
    set(_libraries impctl_core impctl_yaml impctl_robot_files impctl_kdl impctl_mujoco)
    if(t STREQUAL "cli")
      list(PREPEND _libraries impctl_app impctl_json)
    endif()
    impctl_test_program(impctl_fuzz_replay_${t} ${_libraries})
    set(_replay impctl_fuzz_replay_${t})
    set(_method "")
  endif()
  add_test(NAME fuzz.replay.${t}
           COMMAND ${_replay} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(_method)
    set_tests_properties(fuzz.replay.${t} PROPERTIES ENVIRONMENT "${_method}")
  endif()
  # on the Panda in the release build only: under the sanitizers these three took 49 s of
  # make test (2026-12-13), and the 7-joint path is under them in test_no_allocation already
  if(t MATCHES "^(db|pb|im)$" AND NOT IMPCTL_SANITIZE)
    add_test(NAME fuzz.replay.${t}.panda
             COMMAND ${_replay} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.replay.${t}.panda PROPERTIES
      ENVIRONMENT "${_method};IMPCTL_FUZZ_ROBOT=${PROJECT_SOURCE_DIR}/models/panda.xml;IMPCTL_FUZZ_SITE=panda_link8")
  endif()
  if(IMPCTL_FUZZ)
    add_executable(impctl_fuzz_${t} ${_src})
    impctl_fuzz_setup(impctl_fuzz_${t} ${t})
    target_compile_options(impctl_fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(impctl_fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
