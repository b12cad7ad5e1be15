find_package(GTest REQUIRED)
find_program(IMPCTL_PYTHON3 NAMES python3 REQUIRED)  # the doc checks (not the module)
# Debian's, whose packages tools/ensure-deps.sh installs (python3-yaml), whatever python3 is first on PATH
find_program(IMPCTL_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
# the sanitizer build's tests know it (build_kind.hpp)
add_compile_definitions($<$<BOOL:${IMPCTL_SANITIZE}>:IMPCTL_SANITIZED_BUILD>)

# The test programs' own code is compiled at a lower optimisation level than the code it tests:
# -O0 under the sanitizers (Clang's back end with AddressSanitizer is half of a test file's
# compile time), -O1 in an optimised build (GCC); the library, the adapters and the command keep
# the build type's flags. A function template or inline function instantiated both in a test
# file and in a library is one weak (COMDAT) definition in the program, the first the linker
# sees, which would be the test's unoptimised copy, also for the library's own calls (the
# Panda's runs seven times slower under the sanitizers). So the program links the libraries'
# objects whole ahead of its own: their copies come first. docs/performance.md has the figures.
if(IMPCTL_SANITIZE)
  set(_tests_optimization -O0)
elseif(IMPCTL_TSAN OR IMPCTL_FUZZ OR NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set(_tests_optimization "")
else()
  set(_tests_optimization -O1)
endif()
set(IMPCTL_TESTS_OPTIMIZATION "${_tests_optimization}" CACHE STRING
    "Optimisation flag of the test programs' own code (empty: the build type's)")
# impctl_test_program(TARGET LIBRARY...): TARGET's code at IMPCTL_TESTS_OPTIMIZATION, and the
# objects of the impctl libraries it links, named with their dependencies, ahead of its own
function(impctl_test_program target)
  if(NOT IMPCTL_TESTS_OPTIMIZATION)
    return()
  endif()
  target_compile_options(${target} PRIVATE ${IMPCTL_TESTS_OPTIMIZATION})
  set(archives "")
  foreach(library IN LISTS ARGN)
    list(APPEND archives "$<TARGET_FILE:${library}>")
  endforeach()
  if(archives)
    target_link_options(${target} PRIVATE "LINKER:--whole-archive" ${archives} "LINKER:--no-whole-archive")
  endif()
endfunction()

# impctl_add_gtest_suites(TARGET): one CTest entry per GoogleTest suite of TARGET, named by the
# suite (`ctest -R Guard`, `--gtest_filter=Guard.*`), discovered after each build as
# gtest_discover_tests does (tests/cmake/gtest_suites.cmake); a case that calls GTEST_SKIP marks
# its suite skipped, which tools/check-skips.sh then names
# LONG SUITE...: suites of many seconds, started first on a fresh clone (their COST) so that
# none of them runs alone at the end
function(impctl_add_gtest_suites target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LONG")
  set(listing "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake")
  string(REPLACE ";" "," long "${arg_LONG}")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXECUTABLE=$<TARGET_FILE:${target}> -D OUTPUT=${listing} -D TIMEOUT=60
            "-D LONG=${long}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/gtest_suites.cmake
    VERBATIM)
  # the listing is written after a link: a change to its script relinks the program, so that the
  # listing follows the script (a mutant of the script once went unseen: the old listing stayed)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/gtest_suites.cmake)
  # a program not built (the ThreadSanitizer tree builds one) is one test that says so when run
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE "${include_file}"
       "if(EXISTS \"${listing}\")\n  include(\"${listing}\")\nelse()\n"
       "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()

add_executable(impctl_tests
  test_discretize.cpp
  test_appendix.cpp
  test_paper_example.cpp
  test_closed_forms.cpp
  test_robustness.cpp
  test_accuracy.cpp
  test_config.cpp
  test_planar_two_link.cpp
  test_controllers.cpp
  test_scenarios.cpp
  test_guarded_controller.cpp
  test_guard_in_the_loop.cpp
  test_schema.cpp
  test_damped_inverse.cpp
  test_analysis_meets_controllers.cpp
  test_run_metrics.cpp
  test_sensor_and_wall.cpp
  test_scenario_robot_files.cpp
  test_robot_scenario.cpp
  test_bench_floor.cpp
  test_sampled_loop.cpp
  test_tuner.cpp
  test_build_flags.cpp
  test_simulate_json.cpp
  test_arm_tuning.cpp
  test_scenario_features.cpp
  test_initial_scenario.cpp
)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(impctl_tests PRIVATE impctl::core impctl::yaml impctl::json impctl::mujoco impctl::robot_files GTest::gtest_main nlohmann_json::nlohmann_json
                      impctl_warnings)
target_compile_definitions(impctl_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impctl_test_program(impctl_tests impctl_core impctl_yaml impctl_json impctl_robot_files impctl_kdl impctl_mujoco)
impctl_add_gtest_suites(impctl_tests LONG Paper/ScenarioFromFiles PandaWall InitialScenario)

find_package(nlohmann_json 3.10 REQUIRED)
add_executable(impctl_cli_tests test_cli.cpp)
target_link_libraries(impctl_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json impctl_warnings)
target_compile_definitions(impctl_cli_tests PRIVATE IMPCTL_CLI="$<TARGET_FILE:impctl>"
                                                    IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(impctl_cli_tests impctl)
set_target_properties(impctl_cli_tests PROPERTIES UNITY_BUILD OFF)  # one file: nothing to merge
impctl_test_program(impctl_cli_tests)
impctl_add_gtest_suites(impctl_cli_tests LONG Cli)

add_test(NAME tools.ensure_deps_without_root COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_ensure_deps.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tools.robot_models_current COMMAND ${IMPCTL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/robot-models.py --check)
add_test(NAME docs.cited_files_exist COMMAND ${IMPCTL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check-doc-paths.py ${PROJECT_SOURCE_DIR})
# the quoted outputs are the same in either build: checked once, in the release build (85 s of
# the sanitizer build's tests; the CLI's own tests run under the sanitizers)
if(NOT IMPCTL_SANITIZE)
  add_test(NAME docs.quoted_outputs_are_current
           COMMAND bash ${PROJECT_SOURCE_DIR}/tools/doc-outputs.sh --check $<TARGET_FILE:impctl>)
endif()

# the robot models: closed forms, KDL and MuJoCo against each other and against calculus
add_executable(impctl_robot_model_tests test_robot_models.cpp test_simulation_any_robot.cpp test_null_space.cpp
  test_orientation.cpp test_wrench.cpp test_hostile_models.cpp)
target_link_libraries(impctl_robot_model_tests PRIVATE impctl::core impctl::kdl impctl::mujoco GTest::gtest_main impctl_warnings)
target_compile_definitions(impctl_robot_model_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impctl_test_program(impctl_robot_model_tests impctl_core impctl_kdl impctl_mujoco)
impctl_add_gtest_suites(impctl_robot_model_tests)
# tests do not depend on how they are started: the hostile model files again, with the test
# program's stdin a regular file (as under `ctest < file` or in a shell's `while read` loop),
# where an include of /dev/stdin would be read and accepted
add_test(NAME tests.independent_of_stdin
         COMMAND bash -c "exec \"$1\" --gtest_filter='HostileModels.*' < \"$2\""
                 _ $<TARGET_FILE:impctl_robot_model_tests> ${PROJECT_SOURCE_DIR}/models/two_link.xml)

# the plants: MuJoCo's wall and sensor, the built-in and MuJoCo plants against each other
add_executable(impctl_plant_tests test_plants.cpp)
target_link_libraries(impctl_plant_tests PRIVATE impctl::core impctl::yaml impctl::mujoco GTest::gtest_main impctl_warnings)
target_compile_definitions(impctl_plant_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impctl_test_program(impctl_plant_tests impctl_core impctl_yaml impctl_robot_files impctl_kdl impctl_mujoco)
impctl_add_gtest_suites(impctl_plant_tests LONG PlantCrossCheck)

# threads: the sweep's pool on both plants (make test-tsan runs it under ThreadSanitizer)
add_executable(impctl_thread_tests test_threads.cpp)
target_link_libraries(impctl_thread_tests PRIVATE impctl::core impctl::yaml impctl::mujoco GTest::gtest_main impctl_warnings)
target_compile_definitions(impctl_thread_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
impctl_test_program(impctl_thread_tests impctl_core impctl_yaml impctl_robot_files impctl_kdl impctl_mujoco)
impctl_add_gtest_suites(impctl_thread_tests)

add_executable(impctl_no_allocation_tests test_no_allocation.cpp)
target_link_libraries(impctl_no_allocation_tests PRIVATE impctl::core impctl::kdl impctl::mujoco GTest::gtest_main impctl_warnings)
target_compile_definitions(impctl_no_allocation_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# its own objects first, as the usual link order has them: its second net is Eigen's allocation
# check, compiled into this program's copies of Eigen's allocation functions only
# (EIGEN_RUNTIME_NO_MALLOC, test_no_allocation.cpp), which must be the copies the libraries call
impctl_test_program(impctl_no_allocation_tests)
impctl_add_gtest_suites(impctl_no_allocation_tests)

if(IMPCTL_BUILD_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${IMPCTL_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${IMPCTL_PYTHON_PATH};IMPCTL_CLI=$<TARGET_FILE:impctl>;IMPCTL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# the examples run and say what they should; their Python twins print the same lines. Without
# the Python module (the sanitizer build) the twins' test says so and is skipped, as
# tests/allowed-skips.txt allows for that build only.
add_test(NAME examples.cpp
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_examples.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:analyze_my_plant>)
if(IMPCTL_BUILD_PYTHON)
  add_test(NAME examples.python_twins
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_examples.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:analyze_my_plant>
                   "${IMPCTL_PYTHON_EXECUTABLE}" "${IMPCTL_PYTHON_PATH}")
else()
  add_test(NAME examples.python_twins
           COMMAND bash -c "echo 'skipped: this build has no Python module (IMPCTL_BUILD_PYTHON=OFF)'; exit 77")
endif()
set_tests_properties(examples.python_twins PROPERTIES SKIP_RETURN_CODE 77)

# the installed impctl, used from a project of its own (tools/test_install.sh): not under the
# sanitizers, whose libraries a project outside this build could not link without their runtime
if(NOT IMPCTL_SANITIZE AND NOT IMPCTL_TSAN AND NOT IMPCTL_FUZZ)
  add_test(NAME install.staged
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} $<$<BOOL:${IMPCTL_BUILD_PYTHON}>:${IMPCTL_PYTHON_EXECUTABLE}>)
  set_tests_properties(install.staged PROPERTIES TIMEOUT 600)
endif()

# The longest tests first: on a fresh clone CTest has no times of its own (Testing/Temporary/
# CTestCostData.txt) and runs in the order of declaration, where these came last and ran alone
# at the end of the release tests (docs/performance.md). COST: their seconds on 2 cores, roughly
if(IMPCTL_BUILD_PYTHON)
  set_tests_properties(python.pytest PROPERTIES COST 45)
endif()
if(TEST install.staged)
  set_tests_properties(install.staged PROPERTIES COST 32)
endif()
if(TEST docs.quoted_outputs_are_current)
  set_tests_properties(docs.quoted_outputs_are_current PROPERTIES COST 27)
endif()

# every option the shipped configs leave off has a row in docs/reliability.md naming a test that
# exists; in the release build only, which compiles every test (the sanitizer builds leave out the
# Panda's cases that take minutes under ASan, and several rows name those)
if(NOT IMPCTL_SANITIZE AND NOT IMPCTL_TSAN AND NOT IMPCTL_FUZZ)
  add_test(NAME docs.every_option_pinned
           COMMAND ${IMPCTL_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_options_pinned.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:impctl_tests> $<TARGET_FILE:impctl_cli_tests> $<TARGET_FILE:impctl_robot_model_tests>
                   $<TARGET_FILE:impctl_plant_tests> $<TARGET_FILE:impctl_thread_tests> $<TARGET_FILE:impctl_no_allocation_tests>)
endif()

# every GoogleTest suite of these programs is one CTest entry (impctl_add_gtest_suites)
add_test(NAME tests.every_suite_registered
         COMMAND ${IMPCTL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_suites_registered.py ${PROJECT_BINARY_DIR}
                 $<TARGET_FILE:impctl_tests> $<TARGET_FILE:impctl_cli_tests> $<TARGET_FILE:impctl_robot_model_tests>
                 $<TARGET_FILE:impctl_plant_tests> $<TARGET_FILE:impctl_thread_tests> $<TARGET_FILE:impctl_no_allocation_tests>)

# every mutant of make mutants still applies to the code (tools/mutants.py --check)
add_test(NAME tools.mutants_apply COMMAND ${IMPCTL_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/mutants.py --check)

# the skip policy itself: an unlisted skip fails, a listed one passes
add_test(NAME tools.check_skips COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_skips.sh ${PROJECT_SOURCE_DIR})
# the commands only parse, call and print: no function in apps/ over 80 lines; and the counter itself
add_test(NAME tools.apps_functions_short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_function_lengths.sh ${PROJECT_SOURCE_DIR})
add_subdirectory(fuzz)

# the soak (make soak: an hour per method, opt-in); make test runs it for one simulated second,
# in the release build, to keep it building and working
if(NOT IMPCTL_SANITIZE AND NOT IMPCTL_TSAN)
  add_executable(impctl_soak soak/soak.cpp)
  target_link_libraries(impctl_soak PRIVATE impctl::core impctl::yaml impctl_warnings)
  target_compile_definitions(impctl_soak PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME soak.one_second COMMAND impctl_soak --seconds 1)
endif()
