# kestrel_cloud: comparing inspections (scenario pair under data/), PLY/PCD through PCL, the
# `kestrel-tool diff` command, and — when the station is built — the station's map export read
# back by PCL.
kestrel_add_gtest(cloud_diff_test
    SOURCES tst_cloud_diff.cpp box_sampler.h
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
    TIMEOUT 120)
target_include_directories(cloud_diff_tool_test PRIVATE ${PROJECT_SOURCE_DIR}/onboard/tool/src)
target_compile_definitions(cloud_diff_tool_test PRIVATE
    KESTREL_CLOUD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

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
