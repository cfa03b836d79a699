kestrel_add_gtest(test_onboard_daemon
    SOURCES test_sim_pacer.cpp
    LIBS kestrel_daemon
    TIMEOUT 30)
