add_subdirectory(impctl)
