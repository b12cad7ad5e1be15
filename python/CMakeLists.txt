# The Python package `impctl`, built against the system Python (/usr/bin/python3) with pybind11.
# The package is assembled in ${CMAKE_BINARY_DIR}/python/impctl: PYTHONPATH=build/release/python.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (its serial LTO link cost the build a minute; the module is
# glue, its work is in the core)
pybind11_add_module(_impctl NO_EXTRAS bindings.cpp blocks.cpp)
# two translation units compiled side by side (pybind11 makes each slow to compile), not one batch
set_target_properties(_impctl PROPERTIES UNITY_BUILD OFF)
target_link_libraries(_impctl PRIVATE impctl::core impctl::yaml impctl::json impctl::robot_files impctl::mujoco)
target_compile_options(_impctl PRIVATE -Wall -Wextra -Werror)
set(IMPCTL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/impctl)
set_target_properties(_impctl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${IMPCTL_PYTHON_DIR})

file(GLOB IMPCTL_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/impctl/*.py)
foreach(source ${IMPCTL_PY_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${IMPCTL_PYTHON_DIR}/${name} COPYONLY)
endforeach()
set(IMPCTL_PY_SOURCES ${IMPCTL_PY_SOURCES} PARENT_SCOPE)  # cmake/install.cmake installs them
set(IMPCTL_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(IMPCTL_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

# Under ThreadSanitizer: a python3 of our own, the interpreter (libpython, not instrumented)
# inside an executable linked with TSan, so that the instrumented module finds TSan's runtime in
# the process (Debian's python3 with the runtime preloaded crashes at start, as any program here
# does: TSan's dynamic runtime). make test-tsan runs the blocks' thread tests with it.
if(IMPCTL_TSAN)
  find_package(Python COMPONENTS Development.Embed REQUIRED)
  add_executable(impctl_tsan_python tsan_python_main.cpp)
  target_link_libraries(impctl_tsan_python PRIVATE Python::Python)
endif()
