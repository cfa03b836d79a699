# kestrel_driver_mavlink: the pure MAVLink codec for the flight-controller link — MAVLink 2 and 1
# framing with CRC_EXTRA, a resynchronising stream decoder, MAVLink 2 signing (SHA-256 from
# OpenSSL), and the payloads of the messages Kestrel sends or reads. No I/O, no threads, no
# clocks: the caller gives sequence numbers and signing timestamps.
find_package(OpenSSL REQUIRED)
add_library(kestrel_driver_mavlink
    src/crc.cpp
    src/frame.cpp
    src/stream_decoder.cpp
    src/signing.cpp
    src/messages.cpp)
add_library(kestrel::driver_mavlink ALIAS kestrel_driver_mavlink)
target_include_directories(kestrel_driver_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_mavlink PUBLIC kestrel::driver_common PRIVATE OpenSSL::Crypto)
kestrel_warnings(kestrel_driver_mavlink)
