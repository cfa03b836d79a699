# kestrel_driver_mavlink: the pure MAVLink side of the flight-controller link — MAVLink 2 and 1
# framing with CRC_EXTRA, a resynchronising stream decoder, MAVLink 2 signing (SHA-256 from
# OpenSSL), the payloads of the messages Kestrel sends or reads, the conversions to and from
# Kestrel's samples and frames, and the offboard session state machine. No I/O, no threads, no
# clocks: the caller gives sequence numbers, signing timestamps and the time.
find_package(OpenSSL REQUIRED)
add_library(kestrel_driver_mavlink
    src/crc.cpp
    src/frame.cpp
    src/stream_decoder.cpp
    src/signing.cpp
    src/messages.cpp
    src/conversions.cpp
    src/offboard_session.cpp)
add_library(kestrel::driver_mavlink ALIAS kestrel_driver_mavlink)
target_include_directories(kestrel_driver_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_mavlink PUBLIC kestrel::driver_common kestrel::sensors kestrel::onboard_common PRIVATE OpenSSL::Crypto)
kestrel_warnings(kestrel_driver_mavlink)

# kestrel_driver_mavlink_io: the link's I/O part — MavlinkLink (a Boost.Asio serial port, raw
# 8N1, or a UDP socket that replies to its sender; reopened after a failure; frames stamped on
# arrival with an injected clock) and FlightControllerLink (the link + the offboard session + the
# telemetry conversions on one io_context). Callbacks on the caller's io_context thread.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
add_library(kestrel_driver_mavlink_io
    src/link.cpp
    src/fc_link.cpp)
add_library(kestrel::driver_mavlink_io ALIAS kestrel_driver_mavlink_io)
target_include_directories(kestrel_driver_mavlink_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_mavlink_io
    PUBLIC kestrel::driver_mavlink Boost::system Threads::Threads)
target_compile_definitions(kestrel_driver_mavlink_io PUBLIC BOOST_ASIO_NO_DEPRECATED)
kestrel_warnings(kestrel_driver_mavlink_io)
