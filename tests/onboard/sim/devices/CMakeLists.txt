# kestrel_sim_devices: the pure device models driven by the drivers' real decoders (and the MTi
# model by the driver's own configuration sequencer), the byte faults, the pty and TCP ports, and
# EmulatedDevices through real pseudo-terminals, and the real drivers' I/O parts (SCIP 2.0 on the
# pty and on TCP, Xbus, SRF02) against EmulatedDevices in real time. Every wait is bounded; the
# whole run takes a few seconds.
kestrel_add_gtest(sim_devices_test
    SOURCES
        urg_model_test.cpp
        fc_model_test.cpp
        fc_closed_loop_test.cpp
        fc_device_test.cpp
        mti_model_test.cpp
        srf02_model_test.cpp
        fault_injector_test.cpp
        pty_port_test.cpp
        tcp_lidar_port_test.cpp
        emulated_devices_test.cpp
        real_drivers_test.cpp
    LIBS kestrel::sim_devices kestrel::sim kestrel::driver_xbus_io kestrel::driver_srf02_io
         kestrel::driver_scip2_io
    TIMEOUT 60
    PREFIX sim_devices.)
