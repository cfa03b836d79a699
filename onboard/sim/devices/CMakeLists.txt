# kestrel_sim_devices: the simulator's device emulators — the sensor side of the Hokuyo UTM-30LX
# (SCIP 2.0), the XSens MTi (Xbus) and the Devantech SRF02 (serial mode). Pure models (bytes in,
# bytes out, times passed in) built on the drivers' own codecs, byte-level fault injection, and a
# thin POSIX part (pseudo-terminals, a TCP listener) that EmulatedDevices polls from one thread.
add_library(kestrel_sim_devices
    src/urg_model.cpp
    src/fc_model.cpp
    src/mti_model.cpp
    src/srf02_model.cpp
    src/fault_injector.cpp
    src/pty_port.cpp
    src/tcp_lidar_port.cpp
    src/emulated_devices.cpp)
add_library(kestrel::sim_devices ALIAS kestrel_sim_devices)
target_include_directories(kestrel_sim_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_sim_devices
    PUBLIC kestrel::driver_scip2 kestrel::driver_xbus kestrel::driver_srf02 kestrel::driver_mavlink
           kestrel::sensors
           kestrel::sim_env)
kestrel_warnings(kestrel_sim_devices)
