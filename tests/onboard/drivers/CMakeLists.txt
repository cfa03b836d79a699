# Tests of the device drivers; one folder per device, as onboard/drivers/.
foreach(dir scip2 xbus srf02 mavlink)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()

if(KESTREL_BUILD_BENCH AND TARGET kestrel::sim_devices AND TARGET kestrel::control)
    # Prints the drivers' decode cost per frame next to the kestrel SLAM engine's per-scan time
    # (a recorded simulated flight: kestrel-tool bench-slam's, compiled in) and the latency from
    # the emulators' pty writes to the drivers' sample callbacks. Lands in build/bench/.
    add_executable(drivers_bench drivers_bench.cpp
        ${PROJECT_SOURCE_DIR}/onboard/tool/src/slam_eval_flight.cpp)
    target_include_directories(drivers_bench PRIVATE ${PROJECT_SOURCE_DIR}/onboard/tool/src)
    target_link_libraries(drivers_bench PRIVATE kestrel::sim_devices kestrel::sim kestrel::sim_env
        kestrel::control kestrel::slam kestrel::driver_scip2_io kestrel::driver_xbus_io
        kestrel::driver_srf02_io kestrel::protocol)
    kestrel_warnings(drivers_bench)
endif()
