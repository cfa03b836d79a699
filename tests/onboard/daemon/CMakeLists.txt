kestrel_add_gtest(test_onboard_daemon
    SOURCES test_sim_pacer.cpp test_safety_monitor.cpp test_preflight_checklist.cpp test_map_column.cpp test_safety_options.cpp test_loop_timing.cpp
    LIBS kestrel_daemon
    TIMEOUT 30)
