# kestrel_driver_mavlink: CRC vectors, CRC_EXTRA computed from every message's field list against
# the published value, wire order and round trips of every message, v2 truncation and
# zero-extension, MAVLink 1 reading (a published HEARTBEAT frame), the stream decoder on split,
# merged, damaged and unknown input, and MAVLink 2 signing (sign, verify, tamper, replay, key
# files).
kestrel_add_gtest(mavlink_test
    SOURCES
        crc_test.cpp
        messages_test.cpp
        frame_test.cpp
        stream_decoder_test.cpp
        signing_test.cpp
    LIBS kestrel::driver_mavlink
    TIMEOUT 60)

# The pure flight-controller side: FLU/ENU ⇄ FRD/NED conversions and the telemetry samples, and
# the offboard session against a scripted flight controller in simulated time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
kestrel_add_gtest(mavlink_session_test
    SOURCES
        conversions_test.cpp
        offboard_session_test.cpp
    LIBS kestrel::driver_mavlink Eigen3::Eigen
    TIMEOUT 60)

# Interoperability with node-mavlink (npm), an independent implementation: CRC_EXTRA and lengths
# compared, frames exchanged both ways, a signature made on each side verified on the other.
# Skipped with the reason when node or the package is missing; `./kestrel setup` installs it into
# .cache/test-peers (the test itself downloads nothing).
find_package(nlohmann_json 3.10 REQUIRED)
kestrel_add_gtest(mavlink_interop_test
    SOURCES interop_test.cpp
    LIBS kestrel::driver_mavlink nlohmann_json::nlohmann_json
    TIMEOUT 60)
target_compile_definitions(mavlink_interop_test PRIVATE
    KESTREL_INTEROP_DIR="${PROJECT_SOURCE_DIR}/.cache/test-peers"
    KESTREL_INTEROP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/interop/interop.cjs")

# The I/O part against a scripted MAVLink flight controller on a pseudo-terminal and on UDP
# 127.0.0.1: heartbeats, mode switch, arming, a refused arm, telemetry, corrupted frames, the
# heartbeat watchdog and a cut cable (≈ 2 s: real time, bounded waits, nothing timed).
kestrel_add_gtest(mavlink_link_test
    SOURCES link_io_test.cpp
    LIBS kestrel::driver_mavlink_io
    TIMEOUT 60
    LABELS drivers)
