# kestrel_station_core: everything of kestrel-station but main() — link, simulator child, window,
# controls, gamepad, translations, options — so tests drive the real code. kestrel-station: the
# executable. Links widgets/ and protocol/, never onboard/ (it talks to the daemon over RLLC only).
find_package(Qt6 REQUIRED COMPONENTS Widgets Network LinguistTools Charts)
find_package(SDL2 REQUIRED)

add_library(kestrel_station_core STATIC
    src/link/command_sender.cpp
    src/inspector/compare_result.cpp
    src/inspector/compare_window.cpp
    src/inspector/compare_window_view.cpp
    src/pilot/control_panel.cpp
    src/pilot/device_feed.cpp
    src/pilot/estop_guard.cpp
    src/logs/flight_log_analysis.cpp
    src/logs/flight_log_menu.cpp
    src/pilot/gamepad.cpp
    src/pilot/gamepad_pilot.cpp
    src/pilot/gamepad_settings_dialog.cpp
    src/help_dialogs.cpp
    src/inspector/dose_sources_overlay.cpp
    src/inspector/inspector_feed.cpp
    src/inspector/live_dose_sources.cpp
    src/inspector/inspector_window.cpp
    src/main_window.cpp
    src/pilot/map_feed.cpp
    src/logs/log_chooser_dialog.cpp
    src/link/link.cpp
    src/logs/log_download.cpp
    src/logs/mission_report.cpp
    src/logs/label_placement.cpp
    src/logs/report_pdf.cpp
    src/logs/dose_sources_result.cpp
    src/options.cpp
    src/pilot/pilot_seat_controls.cpp
    src/quit_signals.cpp
    src/logs/replay_bar.cpp
    src/logs/replay_command.cpp
    src/logs/report_command.cpp
    src/link/replay_link.cpp
    src/logs/replay_lines.cpp
    src/logs/replay_timeline.cpp
    src/link/rllc_commands.cpp
    src/pilot/route_planner_feed.cpp
    src/link/sim_process.cpp
    src/smoke_test.cpp
    src/station.cpp
    src/pilot/station_controls.cpp
    src/pilot/stick_shaping.cpp
    src/link/tcp_link.cpp
    src/pilot/telemetry_panel.cpp
    src/inspector/tool_job.cpp
    src/translations.cpp
    include/kestrel/station/link/backoff.h
    include/kestrel/station/beam_projection.h
    include/kestrel/station/link/command_sender.h
    include/kestrel/station/inspector/compare_result.h
    include/kestrel/station/inspector/compare_window.h
    include/kestrel/station/pilot/map_feed.h
    include/kestrel/station/pilot/control_panel.h
    include/kestrel/station/pilot/device_feed.h
    include/kestrel/station/pilot/estop_guard.h
    include/kestrel/station/logs/flight_log_analysis.h
    include/kestrel/station/logs/flight_log_menu.h
    include/kestrel/station/pilot/gamepad.h
    include/kestrel/station/pilot/gamepad_pilot.h
    include/kestrel/station/pilot/gamepad_settings_dialog.h
    include/kestrel/station/help_dialogs.h
    include/kestrel/station/inspector/dose_sources_overlay.h
    include/kestrel/station/inspector/inspector_feed.h
    include/kestrel/station/inspector/live_dose_sources.h
    include/kestrel/station/inspector/inspector_window.h
    include/kestrel/station/link/link.h
    include/kestrel/station/main_window.h
    include/kestrel/station/logs/log_catalog.h
    include/kestrel/station/logs/log_chooser_dialog.h
    include/kestrel/station/logs/log_download.h
    include/kestrel/station/logs/mission_report.h
    include/kestrel/station/options.h
    include/kestrel/station/pilot/pilot_seat_controls.h
    include/kestrel/station/quit_signals.h
    include/kestrel/station/logs/replay_bar.h
    include/kestrel/station/logs/replay_command.h
    include/kestrel/station/logs/report_command.h
    include/kestrel/station/link/replay_link.h
    include/kestrel/station/logs/replay_lines.h
    include/kestrel/station/logs/replay_timeline.h
    include/kestrel/station/link/rllc_commands.h
    include/kestrel/station/pilot/route_planner_feed.h
    include/kestrel/station/link/sim_process.h
    include/kestrel/station/smoke_test.h
    include/kestrel/station/station.h
    include/kestrel/station/pilot/station_controls.h
    include/kestrel/station/pilot/stick_shaping.h
    include/kestrel/station/link/tcp_link.h
    include/kestrel/station/pilot/telemetry_panel.h
    include/kestrel/station/inspector/tool_job.h
    include/kestrel/station/translations.h
)
add_library(kestrel::station_core ALIAS kestrel_station_core)
set_target_properties(kestrel_station_core PROPERTIES AUTOMOC ON)
target_include_directories(kestrel_station_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_station_core PUBLIC kestrel::widgets kestrel::cloud_view kestrel::protocol
                      kestrel::sensors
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
