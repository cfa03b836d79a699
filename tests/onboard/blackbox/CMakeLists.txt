# The black-box recorder: queue/drop policy, error handling (disk full, permission denied), kill -9
# durability with a child that records in real time, and kestrel-tool export/log-info; the RLLC
# tap and the LOG download store.
find_package(OpenSSL REQUIRED)
add_executable(blackbox_crash_child crash_child.cpp)
target_link_libraries(blackbox_crash_child PRIVATE kestrel::blackbox)
kestrel_warnings(blackbox_crash_child)

kestrel_add_gtest(test_blackbox_recorder
    SOURCES
        test_recorder.cpp
        test_flight_logs.cpp
        test_recorder_errors.cpp
        test_crash.cpp
        test_one_file.cpp
        test_export.cpp
        test_rllc_tap.cpp
        test_log_store.cpp
        test_change_tracker.cpp
    LIBS kestrel::blackbox kestrel::server kestrel::sim kestrel_rllc_test_client OpenSSL::Crypto
    TIMEOUT 60)
target_include_directories(test_blackbox_recorder PRIVATE ${PROJECT_SOURCE_DIR}/tests/protocol/blackbox)
add_dependencies(test_blackbox_recorder blackbox_crash_child)
target_compile_definitions(test_blackbox_recorder PRIVATE
    KESTREL_BLACKBOX_CRASH_CHILD="$<TARGET_FILE:blackbox_crash_child>"
    $<$<TARGET_EXISTS:kestrel-tool>:KESTREL_TOOL="$<TARGET_FILE:kestrel-tool>">)
if(TARGET kestrel-tool)
    add_dependencies(test_blackbox_recorder kestrel-tool)
endif()

if(KESTREL_BUILD_BENCH)
    add_executable(bench_recorder bench_recorder.cpp)
    target_link_libraries(bench_recorder PRIVATE kestrel::blackbox)
    kestrel_warnings(bench_recorder)
endif()
