kestrel_add_gtest(test_onboard_sensors
    SOURCES
        test_frames.cpp
    LIBS kestrel::sensors
    TIMEOUT 30)
