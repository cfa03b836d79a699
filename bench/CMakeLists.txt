# Benchmarks: executables that print figures (never run by ctest; `./kestrel bench` runs every
# executable in ${CMAKE_BINARY_DIR}/bench). Each compares against a baseline in the same run.
if(TARGET kestrel::widgets)
    add_executable(map_view_bench map_view_bench.cpp)
    target_link_libraries(map_view_bench PRIVATE kestrel::widgets)
    kestrel_warnings(map_view_bench)
    set_target_properties(map_view_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
if(TARGET kestrel::cloud_view)
    add_executable(cloud_view_bench cloud_view_bench.cpp)
    target_link_libraries(cloud_view_bench PRIVATE kestrel::cloud_view)
    kestrel_warnings(cloud_view_bench)
    set_target_properties(cloud_view_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
