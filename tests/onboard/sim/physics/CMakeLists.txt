# Tests of kestrel_sim (the simulator's physics half), each against small World doubles
# (test_worlds.h), so they do not depend on the scenario library.
kestrel_add_gtest(kestrel_sim_physics_tests
    SOURCES
        test_vehicle_dynamics.cpp
        test_battery.cpp
        test_power_module.cpp
        test_imu_model.cpp
        test_imu_errors.cpp
        test_sonar_model.cpp
        test_sonar_errors.cpp
        test_baro_model.cpp
        test_dosimeter_model.cpp
        test_sensor_faults.cpp
        test_simulator.cpp
        test_wind.cpp
    LIBS kestrel::sim
    TIMEOUT 60
    LABELS sim)

if(KESTREL_BUILD_BENCH)
    # Prints simulated seconds per wall second of Simulator::step() in a built-in scenario.
    add_executable(kestrel_sim_physics_bench sim_bench.cpp)
    target_link_libraries(kestrel_sim_physics_bench PRIVATE kestrel::sim)
    kestrel_warnings(kestrel_sim_physics_bench)
endif()
