# kestrel_station_core: everything of kestrel-station but main() — link, simulator child, window,
# options — so tests drive the real code. kestrel-station: the executable.
# Links widgets/ and protocol/, never onboard/ (it talks to the daemon over RLLC only).
find_package(Qt6 REQUIRED COMPONENTS Widgets Network)

add_library(kestrel_station_core STATIC
    src/main_window.cpp
    src/options.cpp
    src/sim_process.cpp
    src/smoke_test.cpp
    src/station.cpp
    src/tcp_link.cpp
    src/telemetry_panel.cpp
    include/kestrel/station/backoff.h
    include/kestrel/station/link.h
    include/kestrel/station/main_window.h
    include/kestrel/station/options.h
    include/kestrel/station/sim_process.h
    include/kestrel/station/smoke_test.h
    include/kestrel/station/station.h
    include/kestrel/station/tcp_link.h
    include/kestrel/station/telemetry_panel.h
)
add_library(kestrel::station_core ALIAS kestrel_station_core)
set_target_properties(kestrel_station_core PROPERTIES AUTOMOC ON)
target_include_directories(kestrel_station_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_station_core PUBLIC kestrel::widgets kestrel::protocol
                      Qt6::Widgets Qt6::Network)
kestrel_warnings(kestrel_station_core)

add_executable(kestrel-station src/main.cpp)
target_link_libraries(kestrel-station PRIVATE kestrel_station_core)
target_compile_definitions(kestrel-station PRIVATE KESTREL_VERSION="${PROJECT_VERSION}")
set_target_properties(kestrel-station PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
kestrel_warnings(kestrel-station)
