# kestrel_station_core: everything of kestrel-station but main() — link, simulator child, window,
# controls, gamepad, translations, options — so tests drive the real code. kestrel-station: the
# executable. Links widgets/ and protocol/, never onboard/ (it talks to the daemon over RLLC only).
find_package(Qt6 REQUIRED COMPONENTS Widgets Network LinguistTools Charts)
find_package(SDL2 REQUIRED)

add_library(kestrel_station_core STATIC
    src/command_sender.cpp
    src/compare_result.cpp
    src/compare_window.cpp
    src/control_panel.cpp
    src/device_feed.cpp
    src/estop_guard.cpp
    src/flight_log_analysis.cpp
    src/flight_log_menu.cpp
    src/gamepad.cpp
    src/gamepad_pilot.cpp
    src/gamepad_settings_dialog.cpp
    src/help_dialogs.cpp
    src/inspector_feed.cpp
    src/inspector_window.cpp
    src/main_window.cpp
    src/map_feed.cpp
    src/log_chooser_dialog.cpp
    src/link.cpp
    src/log_download.cpp
    src/mission_report.cpp
    src/options.cpp
    src/pilot_seat_controls.cpp
    src/quit_signals.cpp
    src/replay_bar.cpp
    src/replay_command.cpp
    src/report_command.cpp
    src/replay_link.cpp
    src/replay_timeline.cpp
    src/rllc_commands.cpp
    src/route_planner_feed.cpp
    src/sim_process.cpp
    src/smoke_test.cpp
    src/station.cpp
    src/station_controls.cpp
    src/stick_shaping.cpp
    src/tcp_link.cpp
    src/telemetry_panel.cpp
    src/tool_job.cpp
    src/translations.cpp
    include/kestrel/station/backoff.h
    include/kestrel/station/beam_projection.h
    include/kestrel/station/command_sender.h
    include/kestrel/station/compare_result.h
    include/kestrel/station/compare_window.h
    include/kestrel/station/map_feed.h
    include/kestrel/station/control_panel.h
    include/kestrel/station/device_feed.h
    include/kestrel/station/estop_guard.h
    include/kestrel/station/flight_log_analysis.h
    include/kestrel/station/flight_log_menu.h
    include/kestrel/station/gamepad.h
    include/kestrel/station/gamepad_pilot.h
    include/kestrel/station/gamepad_settings_dialog.h
    include/kestrel/station/help_dialogs.h
    include/kestrel/station/inspector_feed.h
    include/kestrel/station/inspector_window.h
    include/kestrel/station/link.h
    include/kestrel/station/main_window.h
    include/kestrel/station/log_catalog.h
    include/kestrel/station/log_chooser_dialog.h
    include/kestrel/station/log_download.h
    include/kestrel/station/mission_report.h
    include/kestrel/station/options.h
    include/kestrel/station/pilot_seat_controls.h
    include/kestrel/station/quit_signals.h
    include/kestrel/station/replay_bar.h
    include/kestrel/station/replay_command.h
    include/kestrel/station/report_command.h
    include/kestrel/station/replay_link.h
    include/kestrel/station/replay_timeline.h
    include/kestrel/station/rllc_commands.h
    include/kestrel/station/route_planner_feed.h
    include/kestrel/station/sim_process.h
    include/kestrel/station/smoke_test.h
    include/kestrel/station/station.h
    include/kestrel/station/station_controls.h
    include/kestrel/station/stick_shaping.h
    include/kestrel/station/tcp_link.h
    include/kestrel/station/telemetry_panel.h
    include/kestrel/station/tool_job.h
    include/kestrel/station/translations.h
)
add_library(kestrel::station_core ALIAS kestrel_station_core)
set_target_properties(kestrel_station_core PROPERTIES AUTOMOC ON)
target_include_directories(kestrel_station_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_station_core PUBLIC kestrel::widgets kestrel::cloud_view kestrel::protocol
                      Qt6::Widgets Qt6::Network
                      PRIVATE SDL2::SDL2 Qt6::Charts kestrel::blackbox_format)
kestrel_warnings(kestrel_station_core)

# Translations (translations/README.md). English is the source language. The .ts files cover every
# tr() string of app/ and widgets/; `cmake --build <dir> --target kestrel_station_core_lupdate`
# refreshes them from the sources, and the build compiles them to .qm files embedded under
# :/i18n/. tests/app/tst_translations checks that none is missing or unfinished.
set(KESTREL_TS_FILES
    ${PROJECT_SOURCE_DIR}/translations/kestrel_de.ts
    ${PROJECT_SOURCE_DIR}/translations/kestrel_fr.ts)
file(GLOB_RECURSE kestrel_tr_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/src/*.cpp ${PROJECT_SOURCE_DIR}/app/include/*.h
    ${PROJECT_SOURCE_DIR}/widgets/src/*.cpp ${PROJECT_SOURCE_DIR}/widgets/include/*.h)
qt_add_lupdate(kestrel_station_core TS_FILES ${KESTREL_TS_FILES} SOURCES ${kestrel_tr_sources}
               OPTIONS -locations none -no-obsolete)
# Qt 6.4 rejects QM_FILES_OUTPUT_VARIABLE together with RESOURCE_PREFIX: embed the .qm files here.
qt_add_lrelease(kestrel_station_core TS_FILES ${KESTREL_TS_FILES}
                QM_FILES_OUTPUT_VARIABLE kestrel_qm_files OPTIONS -nounfinished)
qt_add_resources(kestrel_station_core kestrel_translations PREFIX /i18n
                 BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${kestrel_qm_files})

add_executable(kestrel-station src/main.cpp)
target_link_libraries(kestrel-station PRIVATE kestrel_station_core)
target_compile_definitions(kestrel-station PRIVATE KESTREL_VERSION="${PROJECT_VERSION}")
set_target_properties(kestrel-station PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
kestrel_warnings(kestrel-station)
