# QtTest executables for app/ (kestrel-station), offscreen.
find_package(Qt6 REQUIRED COMPONENTS Widgets Network Test Xml LinguistTools)
find_package(SDL2 REQUIRED)

function(kestrel_add_app_test name)
    add_executable(${name} ${ARGN})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE kestrel::station_core Qt6::Test)
    kestrel_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 60 ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endfunction()

kestrel_add_app_test(app_tcp_link tst_tcp_link.cpp rllc_test_server.h)
# Its TLS server double generates a self-signed certificate with OpenSSL, as the daemon does.
find_package(OpenSSL 3 REQUIRED)
target_link_libraries(app_tcp_link PRIVATE OpenSSL::Crypto)
kestrel_add_app_test(app_main_window tst_main_window.cpp rllc_test_server.h)
kestrel_add_app_test(app_controls tst_controls.cpp recording_link.h)
kestrel_add_app_test(app_instruments tst_instruments.cpp recording_link.h)
kestrel_add_app_test(app_map_feed tst_map_feed.cpp recording_link.h)
kestrel_add_app_test(app_route_planner tst_route_planner.cpp recording_link.h)
kestrel_add_app_test(app_device_feed tst_device_feed.cpp recording_link.h)
kestrel_add_app_test(app_translations tst_translations.cpp recording_link.h)
target_link_libraries(app_translations PRIVATE Qt6::Xml)
target_compile_definitions(app_translations PRIVATE
    KESTREL_LUPDATE="$<TARGET_FILE:Qt6::lupdate>" KESTREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
kestrel_add_app_test(app_settings tst_settings.cpp recording_link.h)
# Every instrument label readable at the default window size, in English, German and French.
kestrel_add_app_test(app_labels_fit tst_label_fit.cpp recording_link.h)
kestrel_add_app_test(app_pilot_seat tst_pilot_seat.cpp rllc_test_server.h)
kestrel_add_app_test(app_replay_bar tst_replay_bar.cpp)
target_link_libraries(app_replay_bar PRIVATE kestrel::blackbox_format)
# A log without an RLLC session replayed from its streams: the lines, then the window.
kestrel_add_app_test(app_replay_lines tst_replay_lines.cpp)
kestrel_add_app_test(app_replay_streams tst_replay_streams.cpp)
target_link_libraries(app_replay_streams PRIVATE kestrel::blackbox_format)
kestrel_add_app_test(app_mission_report tst_mission_report.cpp dose_sources_json.h)
target_link_libraries(app_mission_report PRIVATE kestrel::blackbox_format)
kestrel_add_app_test(app_gamepad tst_gamepad.cpp recording_link.h)
target_link_libraries(app_gamepad PRIVATE SDL2::SDL2)
set_tests_properties(app_gamepad PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;SDL_VIDEODRIVER=dummy")

# --help in the language of --lang (the translator is installed before the options are parsed).
add_test(NAME app_station_help_translated COMMAND kestrel-station --lang de --help)
set_tests_properties(app_station_help_translated PROPERTIES TIMEOUT 30
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/help-config"
    PASS_REGULAR_EXPRESSION "Mit einem laufenden kestrel-onboard verbinden")

# Against the real daemon, when it is part of this build.
if(TARGET kestrel-onboard)
    kestrel_add_app_test(app_station_e2e tst_station_e2e.cpp)
    add_dependencies(app_station_e2e kestrel-onboard)
    set_tests_properties(app_station_e2e PROPERTIES TIMEOUT 150)

    # The log download (RLLC LOG) against the real daemon and a scripted double.
    kestrel_add_app_test(app_log_download tst_log_download.cpp recording_link.h)
    add_dependencies(app_log_download kestrel-onboard)
    target_link_libraries(app_log_download PRIVATE kestrel::blackbox_format)
    target_compile_definitions(app_log_download PRIVATE
        KESTREL_ONBOARD_PATH="$<TARGET_FILE:kestrel-onboard>")
    # Replay of a black-box log through a Link, and its determinism against the real daemon.
    kestrel_add_app_test(app_replay tst_replay.cpp)
    add_dependencies(app_replay kestrel-onboard)
    target_link_libraries(app_replay PRIVATE kestrel::blackbox_format)
    target_compile_definitions(app_replay PRIVATE
        KESTREL_ONBOARD_PATH="$<TARGET_FILE:kestrel-onboard>"
        KESTREL_HOP_MISSION="${PROJECT_SOURCE_DIR}/tests/integration/missions/hop.rllc")
    set_tests_properties(app_replay PROPERTIES TIMEOUT 150)
    target_compile_definitions(app_station_e2e PRIVATE
        KESTREL_ONBOARD_PATH="$<TARGET_FILE:kestrel-onboard>")

    # The program itself: exits 0 only after the first TEL. No --onboard: kestrel-onboard is found
    # next to kestrel-station (both in ${CMAKE_BINARY_DIR}/bin).
    # The mission report of a real simulated flight's log, headless (no display at all).
    add_test(NAME app_station_report_from_sim
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_from_sim.sh $<TARGET_FILE:kestrel-onboard>
                     $<TARGET_FILE:kestrel-station>
                     ${PROJECT_SOURCE_DIR}/tests/integration/missions/hop.rllc
                     ${CMAKE_CURRENT_BINARY_DIR}/report-from-sim
                     ${PROJECT_SOURCE_DIR}/tests/integration/missions/sonar-back.rllc)
    set_tests_properties(app_station_report_from_sim PROPERTIES TIMEOUT 240)

    # The station's simulator child dies with the station: SIGTERM/SIGINT quit the station
    # cleanly (status 0, child stopped); a killed station's child ends by itself.
    kestrel_add_app_test(app_station_signals tst_station_signals.cpp)
    add_dependencies(app_station_signals kestrel-station kestrel-onboard)
    target_link_libraries(app_station_signals PRIVATE kestrel::blackbox_format)
    target_compile_definitions(app_station_signals PRIVATE
        KESTREL_STATION_PATH="$<TARGET_FILE:kestrel-station>")
    set_tests_properties(app_station_signals PROPERTIES TIMEOUT 120)

    add_test(NAME app_station_smoke_test COMMAND kestrel-station --smoke-test --sim)
    set_tests_properties(app_station_smoke_test PROPERTIES TIMEOUT 60
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/smoke-config")
endif()

kestrel_add_app_test(app_inspector tst_inspector.cpp recording_link.h dose_sources_json.h)
# Flight logs in the inspector: dose colouring, ToolJob (tool_double.sh), and with the daemon and
# kestrel-tool built, the real post-processing of a simulated flight from the window.
kestrel_add_app_test(app_inspector_log tst_inspector_log.cpp recording_link.h dose_sources_json.h
                     short_flight_log.h
                     tool_double.sh)
target_link_libraries(app_inspector_log PRIVATE kestrel::blackbox_format)
if(TARGET kestrel-tool AND TARGET kestrel-onboard)
    add_dependencies(app_inspector_log kestrel-tool kestrel-onboard)
    target_compile_definitions(app_inspector_log PRIVATE
        KESTREL_TOOL_PATH="$<TARGET_FILE:kestrel-tool>"
        KESTREL_ONBOARD_PATH="$<TARGET_FILE:kestrel-onboard>")
    set_tests_properties(app_inspector_log PROPERTIES TIMEOUT 240)
endif()
# Inspector ▸ Compare inspections: the diff tool's JSON and command line, scripted stand-ins for
# kestrel-tool (failure, garbage, cancel), and with kestrel-tool built the real comparison of the
# scenario pair of tests/onboard/cloud (sampled with its box_sampler.h, hence kestrel::sim_env).
kestrel_add_app_test(app_compare tst_compare.cpp recording_link.h short_flight_log.h)
target_link_libraries(app_compare PRIVATE kestrel::blackbox_format)
if(TARGET kestrel-tool AND TARGET kestrel::sim_env)
    add_dependencies(app_compare kestrel-tool)
    target_link_libraries(app_compare PRIVATE kestrel::sim_env)
    target_include_directories(app_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests/onboard/cloud
                               ${PROJECT_SOURCE_DIR}/onboard/cloud/include)
    target_compile_definitions(app_compare PRIVATE
        KESTREL_TOOL_PATH="$<TARGET_FILE:kestrel-tool>"
        KESTREL_CLOUD_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/onboard/cloud/data")
    set_tests_properties(app_compare PROPERTIES TIMEOUT 120)
endif()
# The same window on screen: OpenGL, so under Xvfb (TOOLCHAIN.md); skips itself on offscreen.
add_executable(app_inspector_render tst_inspector_render.cpp recording_link.h)
set_target_properties(app_inspector_render PROPERTIES AUTOMOC ON)
target_link_libraries(app_inspector_render PRIVATE kestrel::station_core Qt6::Test)
kestrel_warnings(app_inspector_render)
find_program(KESTREL_XVFB_RUN xvfb-run)
if(KESTREL_XVFB_RUN)
    add_test(NAME app_inspector_render COMMAND ${KESTREL_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
                                               $<TARGET_FILE:app_inspector_render>)
    set_tests_properties(app_inspector_render PROPERTIES TIMEOUT 60 ENVIRONMENT QT_QPA_PLATFORM=xcb)
    # Under Xvfb, heap blocks that libraries unloaded at exit (dlclose) still referenced are
    # reported as leaks from "<unknown module>", which no suppression can name; with dlclose made
    # a no-op none is left. So no leak check here (ASan and UBSan stay on); the same window's
    # code is leak-checked offscreen by app_inspector and app_inspector_log.
    kestrel_asan_options(app_inspector_render "detect_leaks=0")
else()
    add_test(NAME app_inspector_render COMMAND app_inspector_render)
    set_tests_properties(app_inspector_render PROPERTIES TIMEOUT 60
                         ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
