# Integration tests: the real kestrel-onboard binary on 127.0.0.1 (ephemeral port) and clients
# written against protocol/ only.
find_package(Threads REQUIRED)
add_library(kestrel_rllc_test_client STATIC rllc_test_client.cpp daemon_process.cpp)
target_include_directories(kestrel_rllc_test_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_rllc_test_client PUBLIC kestrel::protocol)
kestrel_warnings(kestrel_rllc_test_client)

find_package(nlohmann_json 3.10 REQUIRED)  # the flight report, parsed
kestrel_add_gtest(test_integration_onboard
    SOURCES test_onboard_daemon.cpp
    LIBS kestrel_rllc_test_client Threads::Threads nlohmann_json::nlohmann_json
    TIMEOUT 120)
target_compile_definitions(test_integration_onboard
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_TEST_MISSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/missions")
add_dependencies(test_integration_onboard kestrel-onboard)

# The confined-space missions (issue 24 §4) in the real daemon, headless at --speed max: the
# doorway, the take-off beside the auditorium's stage, the workshop's aisles; ≈ 2 s each.
kestrel_add_gtest(test_integration_confined_missions
    SOURCES test_confined_missions.cpp
    LIBS kestrel_rllc_test_client
    TIMEOUT 120)
target_compile_definitions(test_integration_confined_missions
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/missions")
add_dependencies(test_integration_confined_missions kestrel-onboard)

# Issue 20's chimney climb to 40 m and back in the real daemon (round shaft: heading-free fixes
# must localise, no new map); ≈ 6 s.
kestrel_add_gtest(test_integration_chimney_climb
    SOURCES test_chimney_climb.cpp
    LIBS kestrel_rllc_test_client
    TIMEOUT 240)
target_compile_definitions(test_integration_chimney_climb
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/missions")
add_dependencies(test_integration_chimney_climb kestrel-onboard)

# The black box in the real daemon: kill -9 mid-flight, unwritable folder, full disk, download
# over RLLC (LOG). Flies at --speed 1 (the download at 4), ≈ 20 s in all.
find_package(OpenSSL REQUIRED)
kestrel_add_gtest(test_integration_blackbox
    SOURCES test_blackbox_flight.cpp
    LIBS kestrel_rllc_test_client kestrel::blackbox_format OpenSSL::Crypto Threads::Threads
    TIMEOUT 180)
target_compile_definitions(test_integration_blackbox
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
        $<$<TARGET_EXISTS:kestrel-tool>:KESTREL_TOOL="$<TARGET_FILE:kestrel-tool>">)
add_dependencies(test_integration_blackbox kestrel-onboard)
if(TARGET kestrel-tool)
    add_dependencies(test_integration_blackbox kestrel-tool)  # the export of each flight's log
endif()

# A LiDAR outage mid-GOTO, at fixed simulation times (the campaign's injection time varies with
# the machine's load): the headless mission fails, exit 1, on a collision. ≈ 1 s.
add_test(NAME integration_lidar_freeze_mid_goto
         COMMAND kestrel-onboard --sim arena --headless --seed 2 --speed max
                 --mission ${CMAKE_CURRENT_SOURCE_DIR}/missions/lidar-freeze-mid-goto.rllc
                 --blackbox ${CMAKE_CURRENT_BINARY_DIR}/lidar-freeze-mid-goto-blackbox)
kestrel_test_timeout(integration_lidar_freeze_mid_goto 60)
set_tests_properties(integration_lidar_freeze_mid_goto PROPERTIES LABELS integration)

# The fault campaign's short subset (scripts/fault-campaign.py --quick): each run a fresh daemon
# (gamepad-unplug at --speed 1) flying TAKEOFF + the mission's first leg with one fault mid-GOTO,
# checking the documented response, no collision, the geofence and the black box (log-info).
# 5-15 s each. --link-loss-land 10: at --speed max the simulation runs 15-25x real time, so with
# 3 s the link-loss landing began while the new pilot was still logging in under load (2 runs in
# 3 under ctest -j2: "GOTO refused: state land in progress").
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_fault_campaign_tool)
if(TARGET kestrel-tool)
    set(_fault_campaign_tool --tool $<TARGET_FILE:kestrel-tool>)
endif()
foreach(run sonar-timeout lidar-timeout lidar-freeze imu-garbage link-drop pilot-disconnect
            gamepad-unplug)
    add_test(NAME integration_fault_campaign.${run}
             COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/fault-campaign.py
                     --onboard $<TARGET_FILE:kestrel-onboard> ${_fault_campaign_tool}
                     --quick --only ${run} --link-loss-land 10)
    kestrel_test_timeout(integration_fault_campaign.${run} 60)
    set_tests_properties(integration_fault_campaign.${run} PROPERTIES LABELS integration)
endforeach()
# Its two device runs: --through-devices, the LiDAR's and the IMU's pty unplugged for 2 s
# mid-GOTO, read back through the real drivers (EOF, timeout response, re-initialisation, data
# again). Real time (the drivers' timeouts are wall-clock): 40-45 s each.
foreach(run dev-lidar-unplug dev-imu-unplug)
    add_test(NAME integration_fault_campaign.${run}
             COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/fault-campaign.py
                     --onboard $<TARGET_FILE:kestrel-onboard> ${_fault_campaign_tool}
                     --quick --only ${run})
    kestrel_test_timeout(integration_fault_campaign.${run} 120)
    set_tests_properties(integration_fault_campaign.${run} PROPERTIES LABELS integration)
endforeach()

# Transport security in the real daemon: non-loopback plain refused, RLLC over TLS with the
# generated certificate, key rotation by SIGHUP. ≈ 3 s.
kestrel_add_gtest(test_integration_transport
    SOURCES test_transport_security.cpp
    LIBS kestrel_rllc_test_client kestrel_tls_test_client Threads::Threads
    TIMEOUT 60)
target_compile_definitions(test_integration_transport
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>")
add_dependencies(test_integration_transport kestrel-onboard)

# The simulator behind emulated devices, read back through the real drivers (--through-devices):
# the hop mission in real time, clean and with byte-level faults and a LiDAR unplug (≈ 25 s each).
kestrel_add_gtest(test_integration_through_devices
    SOURCES test_through_devices.cpp
    LIBS kestrel_rllc_test_client
    TIMEOUT 200
    LABELS drivers)
target_compile_definitions(test_integration_through_devices
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_TEST_MISSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/missions")
add_dependencies(test_integration_through_devices kestrel-onboard)

# --record-raw in the real daemon (--through-devices, the hop, ≈ 25 s, flown once for the suite):
# the raw stream, the scans and IMU samples decoded again from it equal to the recorded ones,
# kestrel-tool export/decode of the device bytes, slam-eval --log --from-raw's ATE.
kestrel_add_gtest(test_integration_record_raw
    SOURCES test_record_raw.cpp
    LIBS kestrel_rllc_test_client kestrel::blackbox_raw
    TIMEOUT 240
    LABELS drivers)
target_compile_definitions(test_integration_record_raw
    PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_TEST_MISSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/missions"
        $<$<TARGET_EXISTS:kestrel-tool>:KESTREL_TOOL="$<TARGET_FILE:kestrel-tool>">)
add_dependencies(test_integration_record_raw kestrel-onboard)
if(TARGET kestrel-tool)
    add_dependencies(test_integration_record_raw kestrel-tool)
endif()

# kestrel-tool dose-sources on the sellafield survey (issue 23 §2): flown once for the suite at
# --speed max with honest sensors, the estimate against the scenario file's sources; its errors.
if(TARGET kestrel-tool)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
    kestrel_add_gtest(test_integration_dose_sources
        SOURCES test_dose_sources.cpp
        LIBS kestrel_rllc_test_client kestrel::blackbox_format nlohmann_json::nlohmann_json
             Eigen3::Eigen
        TIMEOUT 400)
    target_compile_definitions(test_integration_dose_sources
        PRIVATE KESTREL_ONBOARD_BINARY="$<TARGET_FILE:kestrel-onboard>"
                KESTREL_TOOL="$<TARGET_FILE:kestrel-tool>"
                KESTREL_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/missions"
                KESTREL_TEST_MISSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/missions")
    add_dependencies(test_integration_dose_sources kestrel-onboard kestrel-tool)
endif()
