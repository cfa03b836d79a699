# kestrel_driver_srf02: command bytes, reply lengths and units, range replies into SonarSamples
# (no echo, out of range, malformed replies).
kestrel_add_gtest(srf02_test
    SOURCES
        command_test.cpp
        reply_test.cpp
    LIBS kestrel::driver_srf02
    TIMEOUT 60)

# kestrel_driver_srf02_io: Srf02SerialDevice against an emulated SRF02 on a pseudo-terminal
# (scripted ranges and stamps, no lock, garbage, a silent sonar's stall, unplug and reconnection
# through a re-pointed symlink, a missing path, stop() during a pending request). The emulated
# sonar's protocol is the simulator's Srf02Model (onboard/sim/devices).
kestrel_add_gtest(srf02_io_test
    SOURCES
        srf02_emulator.cpp
        serial_device_test.cpp
    LIBS kestrel::driver_srf02_io kestrel::sim_devices
    TIMEOUT 60)
