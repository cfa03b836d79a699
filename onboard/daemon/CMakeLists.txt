# kestrel-onboard: the daemon's options, wiring and main.
#   kestrel_daemon      everything but main() and the simulator: the flight loop over any sensor
#                       source and actuator (flight_loop.h), the stack, safety, the server wiring,
#                       and the real devices' source (device_source.h) over the drivers.
#                       It never links the simulator: a flight build leaves it out.
#   kestrel_daemon_sim  the simulator as one more source, actuator and evaluator (sim_backend.h),
#                       in process or behind emulated devices (through_devices_source.h).
find_package(nlohmann_json 3.10 REQUIRED)  # the vehicle file (device_options.h)
add_library(kestrel_daemon STATIC
    options.cpp
    options_app.cpp
    idle_vehicle.cpp
    flight_loop.cpp
    flight_loop_commands.cpp
    flight_loop_routes.cpp
    flight_loop_report.cpp
    flight_loop_record.cpp
    flight_loop_status.cpp
    vehicle_stack.cpp
    slam_worker.cpp
    scan_rays.cpp
    thread_priority.cpp
    flight_report.cpp
    loop_timing.cpp
    daemon.cpp
    device_sensors.cpp
    device_source.cpp
    device_options.cpp
    device_backend.cpp
)
target_include_directories(kestrel_daemon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    # fault_names.h only: the --fault option's names, header-only (no simulator code).
    ${PROJECT_SOURCE_DIR}/onboard/sim/physics/include)
target_link_libraries(kestrel_daemon PUBLIC kestrel::server kestrel::protocol
    kestrel::control kestrel::safety kestrel::slam kestrel::planning kestrel::mission kestrel::blackbox
    kestrel::driver_scip2_io kestrel::driver_xbus_io kestrel::driver_srf02_io
    kestrel::driver_mavlink_io
    kestrel::onboard_json  # the flight report (flight_report.h)
    nlohmann_json::nlohmann_json)
# The command line (options_app.h): CLI11, behind options.h.
target_link_libraries(kestrel_daemon PRIVATE kestrel::cli)
kestrel_warnings(kestrel_daemon)

add_library(kestrel_daemon_sim STATIC sim_backend.cpp through_devices_source.cpp)
target_link_libraries(kestrel_daemon_sim PUBLIC kestrel_daemon kestrel::sim kestrel::sim_devices)
kestrel_warnings(kestrel_daemon_sim)

# kestrel-onboard, with or without the simulator (KESTREL_ONBOARD_SIM), and the flight build
# under its own name in every configuration, so that the linkage tests can check it.
function(kestrel_onboard_executable name with_sim)
    add_executable(${name} main.cpp)
    if(with_sim)
        target_link_libraries(${name} PRIVATE kestrel_daemon_sim)
        target_compile_definitions(${name} PRIVATE KESTREL_ONBOARD_SIM=1)
    else()
        target_link_libraries(${name} PRIVATE kestrel_daemon)
        target_compile_definitions(${name} PRIVATE KESTREL_ONBOARD_SIM=0)
    endif()
    target_compile_definitions(${name} PRIVATE KESTREL_VERSION="${PROJECT_VERSION}")
    # Next to kestrel-station, which starts it for --sim.
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    kestrel_warnings(${name})
endfunction()
kestrel_onboard_executable(kestrel-onboard ${KESTREL_ONBOARD_SIM})
kestrel_onboard_executable(kestrel-onboard-nosim OFF)
