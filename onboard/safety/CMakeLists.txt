# kestrel_safety: the vehicle-level safety logic the flight loop applies (README.md): the sensor
# watchdogs and failsafes of the seed's Table 5.2 (safety_monitor.h), the pre-flight checklist,
# the battery monitor and the sensor-frame guard. Pure logic, no I/O, no threads.
add_library(kestrel_safety STATIC
    src/safety_monitor.cpp
    src/preflight_checklist.cpp
    src/battery_monitor.cpp
    src/frame_guard.cpp
)
add_library(kestrel::safety ALIAS kestrel_safety)
target_include_directories(kestrel_safety PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_safety PUBLIC kestrel::control kestrel::sensors)
kestrel_warnings(kestrel_safety)
