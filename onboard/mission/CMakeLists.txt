# kestrel_mission: mission scripts (RLLC command lists) and their runner. Pure.
add_library(kestrel_mission STATIC src/mission_script.cpp src/mission_runner.cpp)
add_library(kestrel::mission ALIAS kestrel_mission)
target_include_directories(kestrel_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_mission PUBLIC kestrel::protocol)
kestrel_warnings(kestrel_mission)
