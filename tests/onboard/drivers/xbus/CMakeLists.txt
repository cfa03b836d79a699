# kestrel_driver_xbus: framing (checksum, extended length, resync, split frames), MTData2 items in
# every precision, the Error and output-configuration payloads, the ImuSample conversion, and the
# real MTi-G-710 capture against its golden decode when ../shared is there.
kestrel_add_gtest(xbus_test
    SOURCES
        framing_test.cpp
        stream_decoder_test.cpp
        mtdata2_test.cpp
        error_message_test.cpp
        device_info_test.cpp
        imu_conversion_test.cpp
        golden_capture_test.cpp
    LIBS kestrel::driver_xbus
    TIMEOUT 60)
target_compile_definitions(xbus_test PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}")

# kestrel_driver_xbus_io: the configuration sequencer alone (pure), and XbusSerialDevice against
# an emulated MTi on a pseudo-terminal (configuration, samples, damage in the stream, Error
# replies, stall, unplug and reconnection through a re-pointed symlink, missing device, stop()).
# The emulated MTi's protocol is the simulator's MtiModel (onboard/sim/devices).
kestrel_add_gtest(xbus_io_test
    SOURCES
        config_sequencer_test.cpp
        imu_replay_test.cpp
        mti_emulator.cpp
        serial_device_test.cpp
    LIBS kestrel::driver_xbus_io kestrel::sim_devices
    TIMEOUT 60)
