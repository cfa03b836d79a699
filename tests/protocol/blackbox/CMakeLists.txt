# Black-box log format: round trip, truncation at random bytes, WAL scanner. Bench: write figures.
find_package(SQLite3 REQUIRED)  # the checkpointed-log test drives SQLite directly
kestrel_add_gtest(test_blackbox_format
    SOURCES
        test_log_round_trip.cpp
        test_truncation.cpp
        test_checkpointed_cut.cpp
        test_format_versions.cpp
        test_failsafe_episodes.cpp
    LIBS kestrel::blackbox_format SQLite::SQLite3
    TIMEOUT 60)
target_include_directories(test_blackbox_format PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(KESTREL_BUILD_BENCH)
    add_executable(bench_blackbox bench_blackbox.cpp)
    target_link_libraries(bench_blackbox PRIVATE kestrel::blackbox_format)
    target_include_directories(bench_blackbox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/tests/support)
    kestrel_warnings(bench_blackbox)
endif()
