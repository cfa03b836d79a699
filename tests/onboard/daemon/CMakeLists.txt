kestrel_add_gtest(test_onboard_daemon
    SOURCES test_sim_pacer.cpp test_safety_options.cpp test_sim_options.cpp test_loop_timing.cpp
        test_flight_report.cpp test_sim_truth_record.cpp
    LIBS kestrel_daemon_sim
    TIMEOUT 30)

# SLAM on its own thread (SlamWorker, VehicleStack's timing modes); its own executable so the
# TSan build can run it alone (≈ 3 s here, 51 s under TSan on the loaded 2-core machine).
kestrel_add_gtest(test_onboard_daemon_slam
    SOURCES test_slam_worker.cpp test_vehicle_stack_slam.cpp
    LIBS kestrel_daemon_sim
    TIMEOUT 180)

# SimBackend's TEL dose keys on a scenario with radiation sources (≈ 1.5 s: the sim at --speed max).
kestrel_add_gtest(test_onboard_daemon_dose
    SOURCES test_sim_backend_dose.cpp
    LIBS kestrel_daemon_sim
    TIMEOUT 60)

# Closed-loop failsafes in the arena (≈ 5 s): collision avoidance stopping a GOTO short
# (abandoned, not reached) and a low-battery return; a critical-battery landing refusing commands.
kestrel_add_gtest(test_onboard_daemon_failsafes
    SOURCES test_vehicle_stack_failsafes.cpp
    LIBS kestrel_daemon_sim
    TIMEOUT 60)

# FlightLoop over scripted sources and a recording actuator (frame checks, a silent source, the
# actuator's health), and ground truth never reaching the stack (a short arena mission flown,
# then replayed without the evaluator; ≈ 3 s).
kestrel_add_gtest(test_onboard_daemon_flight_loop
    SOURCES test_flight_loop.cpp
    LIBS kestrel_daemon_sim
    TIMEOUT 120)

# The vehicle's devices: the command line and vehicle file (pure), and DeviceSource over the real
# Xbus, SRF02 and MAVLink drivers against the emulated devices / scripted flight controller of the
# driver tests on pseudo-terminals.
kestrel_add_gtest(test_onboard_daemon_devices
    SOURCES test_device_options.cpp test_device_source.cpp test_device_fc.cpp
        ${PROJECT_SOURCE_DIR}/tests/onboard/drivers/xbus/mti_emulator.cpp
        ${PROJECT_SOURCE_DIR}/tests/onboard/drivers/srf02/srf02_emulator.cpp
    LIBS kestrel_daemon kestrel::sim_devices
    TIMEOUT 60
    LABELS drivers)
target_include_directories(test_onboard_daemon_devices PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/onboard/drivers/xbus ${PROJECT_SOURCE_DIR}/tests/onboard/drivers/srf02
    ${PROJECT_SOURCE_DIR}/tests/onboard/drivers/mavlink)
