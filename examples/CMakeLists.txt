foreach(example analyze_my_plant simulate_contact guarded_loop)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE impctl::core impctl_warnings)
endforeach()
