# kestrel_control: pure flight-control libraries — height, estimator, motion planner, PID
# controllers (thesis and kestrel), PieEye collision avoidance, and the FlightStack that composes
# them. No I/O, no threads; time is injected through the samples' timestamps.
add_library(kestrel_control
    src/pid.cpp
    src/ramp_profile.cpp
    src/motion_planner.cpp
    src/height_estimator.cpp
    src/floor_memory.cpp
    src/estimator.cpp
    src/imu_validator.cpp
    src/hover_estimator.cpp
    src/controller.cpp
    src/pie_eye.cpp
    src/pie_eye_passage.cpp
    src/flight_stack.cpp
    src/loop_terms.cpp)
add_library(kestrel::control ALIAS kestrel_control)
target_include_directories(kestrel_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(kestrel_control PUBLIC kestrel::sensors kestrel::onboard_common Eigen3::Eigen)
kestrel_warnings(kestrel_control)
