# kestrel_cloud: comparing inspections (scenario pair under data/), PLY/PCD through PCL, the
# `kestrel-tool diff` command, and — when the station is built — the station's map export read
# back by PCL.
kestrel_add_gtest(cloud_diff_test
    SOURCES tst_cloud_diff.cpp tst_visibility_map.cpp box_sampler.h
    LIBS kestrel::cloud kestrel::sim_env
    TIMEOUT 120)
target_compile_definitions(cloud_diff_test PRIVATE
    KESTREL_CLOUD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

kestrel_add_gtest(cloud_diff_tool_test
    SOURCES tst_diff_command.cpp box_sampler.h
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/diff_command.cpp
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/arguments.cpp
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/command_line.cpp
    LIBS kestrel::cloud kestrel::sim_env kestrel::onboard_json kestrel::cli
         kestrel_tool_reprocess kestrel_tool_pcl
    TIMEOUT 120)
target_include_directories(cloud_diff_tool_test PRIVATE ${PROJECT_SOURCE_DIR}/onboard/tool/src)
target_compile_definitions(cloud_diff_tool_test PRIVATE
    KESTREL_CLOUD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# kestrel-tool diff on two flights' logs, flown here by the daemon (issue 23 §3): two short flights
# (data/arena_short.rllc) at --speed max, both re-run by the dense engine, then the visibility-aware
# diff. ~100 s on 2 shared cores.
if(TARGET kestrel-onboard)
    set(tool_src ${PROJECT_SOURCE_DIR}/onboard/tool/src)
    kestrel_add_gtest(cloud_diff_flights_test
        SOURCES tst_diff_flights.cpp ${tool_src}/diff_command.cpp ${tool_src}/arguments.cpp
                ${tool_src}/command_line.cpp
        LIBS kestrel::cloud kestrel::onboard_json kestrel::cli kestrel_tool_reprocess
             kestrel_tool_pcl
        TIMEOUT 240)
    target_include_directories(cloud_diff_flights_test PRIVATE ${tool_src})
    target_compile_definitions(cloud_diff_flights_test PRIVATE
        KESTREL_CLOUD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
        KESTREL_ONBOARD="$<TARGET_FILE:kestrel-onboard>"
        KESTREL_DIFF_MISSION="${CMAKE_CURRENT_SOURCE_DIR}/data/arena_short.rllc")
    add_dependencies(cloud_diff_flights_test kestrel-onboard)
endif()

if(TARGET kestrel::cloud_math)
    kestrel_add_gtest(cloud_export_pcl_test
        SOURCES tst_cloud_export_pcl.cpp
        LIBS kestrel::cloud kestrel::cloud_math)
endif()

kestrel_add_gtest(cloud_accuracy_tool_test
    SOURCES tst_cloud_accuracy_command.cpp
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/cloud_accuracy_command.cpp
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/arguments.cpp
            ${PROJECT_SOURCE_DIR}/onboard/tool/src/command_line.cpp
    LIBS kestrel::cloud kestrel::sim_env kestrel::protocol kestrel::onboard_json kestrel::cli
    TIMEOUT 60)
target_include_directories(cloud_accuracy_tool_test PRIVATE ${PROJECT_SOURCE_DIR}/onboard/tool/src)
