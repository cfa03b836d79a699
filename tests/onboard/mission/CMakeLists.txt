kestrel_add_gtest(test_mission
    SOURCES test_mission_script.cpp test_mission_runner.cpp
    LIBS kestrel::mission
    TIMEOUT 30)
target_compile_definitions(test_mission PRIVATE
    KESTREL_MISSION_DIR="${PROJECT_SOURCE_DIR}/resources/missions")
