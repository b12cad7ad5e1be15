find_package(GTest REQUIRED)
include(GoogleTest)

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
)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(impctl_tests PRIVATE impctl::core impctl::yaml GTest::gtest_main nlohmann_json::nlohmann_json impctl_warnings)
target_compile_definitions(impctl_tests PRIVATE IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(impctl_tests DISCOVERY_TIMEOUT 60)

find_package(nlohmann_json 3.10 REQUIRED)
add_executable(impctl_cli_tests test_cli.cpp)
target_link_libraries(impctl_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json impctl_warnings)
target_compile_definitions(impctl_cli_tests PRIVATE IMPCTL_CLI="$<TARGET_FILE:impctl>"
                                                    IMPCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(impctl_cli_tests impctl)
gtest_discover_tests(impctl_cli_tests DISCOVERY_TIMEOUT 60)

add_test(NAME tools.ensure_deps_without_root COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_ensure_deps.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.quoted_outputs_are_current
         COMMAND bash ${PROJECT_SOURCE_DIR}/tools/doc-outputs.sh --check $<TARGET_FILE:impctl>)

add_executable(impctl_no_allocation_tests test_no_allocation.cpp)
target_link_libraries(impctl_no_allocation_tests PRIVATE impctl::core GTest::gtest_main impctl_warnings)
gtest_discover_tests(impctl_no_allocation_tests DISCOVERY_TIMEOUT 60)

if(IMPCTL_BUILD_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${IMPCTL_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${IMPCTL_PYTHON_PATH};IMPCTL_CLI=$<TARGET_FILE:impctl>;IMPCTL_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# the examples run, and say what they should (C++ and Python twins give the same numbers)
add_test(NAME examples.cpp_and_python_twins
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_examples.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:analyze_my_plant>
                 "${IMPCTL_PYTHON_EXECUTABLE}" "${IMPCTL_PYTHON_PATH}")
add_subdirectory(fuzz)
