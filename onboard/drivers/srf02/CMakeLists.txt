# kestrel_driver_srf02: the pure serial-mode codec of the Devantech SRF02 sonar — the two-byte
# commands and the decode of the two-byte range reply into a SonarSample. No I/O, no threads, no
# clocks: the caller stamps samples with its own time.
add_library(kestrel_driver_srf02
    src/command.cpp
    src/reply.cpp)
add_library(kestrel::driver_srf02 ALIAS kestrel_driver_srf02)
target_include_directories(kestrel_driver_srf02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_srf02 PUBLIC kestrel::sensors kestrel::driver_common)
kestrel_warnings(kestrel_driver_srf02)

# kestrel_driver_srf02_io: Srf02SerialDevice, which polls one SRF02 over a Boost.Asio serial port
# (9600 8N2), one ranging request at a time with a reply timeout, arrival stamps from an injected
# clock, stall detection and reconnection. Callbacks on the caller's io_context thread.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
add_library(kestrel_driver_srf02_io
    src/serial_device.cpp)
add_library(kestrel::driver_srf02_io ALIAS kestrel_driver_srf02_io)
target_include_directories(kestrel_driver_srf02_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_srf02_io
    PUBLIC kestrel::driver_srf02 Boost::system Threads::Threads)
target_compile_definitions(kestrel_driver_srf02_io PUBLIC BOOST_ASIO_NO_DEPRECATED)
kestrel_warnings(kestrel_driver_srf02_io)
