# kestrel_driver_xbus: the pure Xbus codec of the XSens MTi family — message framing (encoder,
# resynchronising stream decoder), MTData2 parsing, the SetOutputConfiguration payload, the Error
# message, and the conversion to Kestrel's ImuSample. No I/O, no threads, no clocks: the caller
# stamps samples with its own time.
add_library(kestrel_driver_xbus
    src/message.cpp
    src/encoder.cpp
    src/stream_decoder.cpp
    src/data_id.cpp
    src/mtdata2.cpp
    src/output_config.cpp
    src/error_message.cpp
    src/imu_conversion.cpp
    src/device_info.cpp
    src/imu_replay.cpp)
add_library(kestrel::driver_xbus ALIAS kestrel_driver_xbus)
target_include_directories(kestrel_driver_xbus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_xbus PUBLIC kestrel::sensors kestrel::driver_common)
kestrel_warnings(kestrel_driver_xbus)

# kestrel_driver_xbus_io: the MTi driver's I/O part — the pure configuration sequencer (requests,
# Acks, timeouts, retries; MTData2 → ImuSample in measurement) and XbusSerialDevice, which runs
# it over a Boost.Asio serial port with arrival stamps from an injected clock, stall detection
# and reconnection. Callbacks on the caller's io_context thread.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
add_library(kestrel_driver_xbus_io
    src/config_sequencer.cpp
    src/serial_device.cpp)
add_library(kestrel::driver_xbus_io ALIAS kestrel_driver_xbus_io)
target_include_directories(kestrel_driver_xbus_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_driver_xbus_io
    PUBLIC kestrel::driver_xbus Boost::system Threads::Threads)
target_compile_definitions(kestrel_driver_xbus_io PUBLIC BOOST_ASIO_NO_DEPRECATED)
kestrel_warnings(kestrel_driver_xbus_io)
