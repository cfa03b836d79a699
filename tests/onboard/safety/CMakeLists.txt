# The safety library alone: Table 5.2's watchdogs and failsafes, the checklist, the battery
# monitor (the frame guard is exercised through the flight loop: tests/onboard/daemon and the
# fault campaign).
kestrel_add_gtest(test_onboard_safety
    SOURCES test_safety_monitor.cpp test_preflight_checklist.cpp test_battery_monitor.cpp
    LIBS kestrel::safety
    TIMEOUT 30)
