# kestrel-tool's simulated evaluation flight (slam-eval --sim, bench-slam): the route clipped
# against the world's geometry, and short flights in the tight scenarios staying collision-free.
# The flight's source is compiled in (the tool has no library of its own).
set(tool_src ${PROJECT_SOURCE_DIR}/onboard/tool/src)
kestrel_add_gtest(slam_eval_flight_test
    SOURCES slam_eval_flight_test.cpp ${tool_src}/slam_eval_flight.cpp
    LIBS kestrel::slam kestrel::sim kestrel::sim_env kestrel::control
    TIMEOUT 120)
target_include_directories(slam_eval_flight_test PRIVATE ${tool_src})

# kestrel-tool decode: raw captures through the drivers' codecs (the real MTi capture when
# ../shared is there), damage counted, bad usage refused.
find_package(nlohmann_json 3.10 REQUIRED)
kestrel_add_gtest(decode_command_test
    SOURCES decode_command_test.cpp ${tool_src}/decode_command.cpp ${tool_src}/command_line.cpp
            ${tool_src}/arguments.cpp
    LIBS kestrel::driver_xbus kestrel::driver_scip2 kestrel::driver_srf02 kestrel::driver_mavlink
        kestrel::blackbox_raw kestrel::onboard_json kestrel::cli
        nlohmann_json::nlohmann_json
    TIMEOUT 60)
target_include_directories(decode_command_test PRIVATE ${tool_src})
target_compile_definitions(decode_command_test PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}")

# kestrel-tool emulate as a process: device links while it runs, ground truth rows, the stop at
# --duration and at SIGTERM, bad --fault refused. It runs the built tool (about 2 s of real time).
kestrel_add_gtest(emulate_command_test
    SOURCES emulate_command_test.cpp
    TIMEOUT 90
    PREFIX emulate.)
target_compile_definitions(emulate_command_test PRIVATE
    KESTREL_TOOL_PATH="$<TARGET_FILE:kestrel-tool>")
add_dependencies(emulate_command_test kestrel-tool)
