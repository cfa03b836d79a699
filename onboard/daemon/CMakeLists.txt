# kestrel-onboard: the daemon's options, wiring and main. kestrel_daemon holds everything but
# main() so tests can use the option parser and the lead can plug vehicle backends in.
add_library(kestrel_daemon STATIC
    options.cpp
    idle_vehicle.cpp
    sim_backend.cpp
    vehicle_stack.cpp
    slam_worker.cpp
    thread_priority.cpp
    safety_monitor.cpp
    preflight_checklist.cpp
    map_column.cpp
    flight_report.cpp
    loop_timing.cpp
    daemon.cpp
)
target_include_directories(kestrel_daemon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_daemon PUBLIC kestrel::server kestrel::protocol kestrel::sim
    kestrel::control kestrel::slam kestrel::mission kestrel::blackbox)
kestrel_warnings(kestrel_daemon)

add_executable(kestrel-onboard main.cpp)
target_link_libraries(kestrel-onboard PRIVATE kestrel_daemon)
target_compile_definitions(kestrel-onboard PRIVATE KESTREL_VERSION="${PROJECT_VERSION}")
# Next to kestrel-station, which starts it for --sim.
set_target_properties(kestrel-onboard PROPERTIES
    OUTPUT_NAME kestrel-onboard
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
kestrel_warnings(kestrel-onboard)
