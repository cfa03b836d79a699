# kestrel_driver_scip2: the pure codec of Hokuyo SCIP 2.0 LiDARs (UTM-30LX and family): host
# command encoder, response stream decoder, VV/PP/II and scan decoders, a sensor-side response
# encoder (for tests and the device emulator) and the time-stamp unwrapper/aligner. No I/O, no
# threads, no clocks: host arrival times are passed in. Also the pure handshake sequencer
# (QT, SCIP2.0, VV, PP, II, BM, MD/ME: replies in, commands out, timeouts by the caller's time).
add_library(kestrel_driver_scip2
    src/encoding.cpp
    src/commands.cpp
    src/command_parser.cpp
    src/status.cpp
    src/stream_decoder.cpp
    src/info.cpp
    src/scan.cpp
    src/responder.cpp
    src/time_filter.cpp
    src/handshake.cpp
    src/scan_replay.cpp)
add_library(kestrel::driver_scip2 ALIAS kestrel_driver_scip2)
target_include_directories(kestrel_driver_scip2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_scip2 PUBLIC kestrel::sensors kestrel::driver_common)
kestrel_warnings(kestrel_driver_scip2)

# kestrel_driver_scip2_io: Scip2Device, the Boost.Asio part: a serial/USB-ACM port (115200 8N1)
# or a TCP connection (tcp:HOST[:PORT]), the handshake, the continuous MD/ME stream delivered as
# DecodedScans with host-time stamps (ClockAligner with the sweep's data latency), stall
# detection, reconnection. Callbacks on the caller's io_context thread.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
add_library(kestrel_driver_scip2_io
    src/device.cpp)
add_library(kestrel::driver_scip2_io ALIAS kestrel_driver_scip2_io)
target_include_directories(kestrel_driver_scip2_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_scip2_io
    PUBLIC kestrel::driver_scip2 Boost::system Threads::Threads)
target_compile_definitions(kestrel_driver_scip2_io PUBLIC BOOST_ASIO_NO_DEPRECATED)
kestrel_warnings(kestrel_driver_scip2_io)
