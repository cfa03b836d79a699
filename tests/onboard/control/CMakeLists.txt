# Tests of kestrel_control: unit tests of each part (pure, fast), and closed-loop flights with the
# simulator as the plant (position fixes from a SLAM stand-in, see closed_loop.h).
kestrel_add_gtest(kestrel_control_tests
    SOURCES
        test_ramp_profile.cpp
        test_motion_planner.cpp
        test_pid.cpp
        test_estimator.cpp
        test_imu_validator.cpp
        test_height.cpp
        test_floor_memory.cpp
        test_pie_eye.cpp
        test_pie_eye_confined.cpp
        test_loop_terms.cpp
    LIBS kestrel::control
    TIMEOUT 60
    LABELS control)

kestrel_add_gtest(kestrel_control_closed_loop_tests
    SOURCES
        closed_loop.cpp
        test_closed_loop.cpp
        test_flight_stack.cpp
        test_height_closed_loop.cpp
        test_controller_steps.cpp
    LIBS kestrel::control kestrel::sim
    TIMEOUT 120
    LABELS control)
