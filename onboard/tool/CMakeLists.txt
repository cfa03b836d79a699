# kestrel-tool: offline commands (one subcommand per file under src/; the table in main.cpp).
add_executable(kestrel-tool
    src/main.cpp
    src/arguments.cpp
    src/scan_command.cpp
    src/scenarios_command.cpp
    src/slam_eval.cpp
)
target_link_libraries(kestrel-tool PRIVATE kestrel::sim_env kestrel::slam)
if(TARGET kestrel::cloud)  # kestrel-tool diff (onboard/cloud)
    target_sources(kestrel-tool PRIVATE src/diff_command.cpp)
    target_link_libraries(kestrel-tool PRIVATE kestrel::cloud)
endif()
set_target_properties(kestrel-tool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
kestrel_warnings(kestrel-tool)
install(TARGETS kestrel-tool RUNTIME DESTINATION bin)
