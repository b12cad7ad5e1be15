add_subdirectory(yaml)
add_subdirectory(json)
