find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)
# A blocking RLLC-over-TLS client, also used by tests/integration.
add_library(kestrel_tls_test_client STATIC tls_test_client.cpp)
target_include_directories(kestrel_tls_test_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_tls_test_client PUBLIC kestrel::protocol OpenSSL::SSL OpenSSL::Crypto)
kestrel_warnings(kestrel_tls_test_client)

kestrel_add_gtest(test_onboard_server
    SOURCES
        test_command_dispatcher.cpp
        test_component_registry.cpp
        test_write_queue.cpp
        test_rate_meter.cpp
        test_messenger.cpp
        test_log.cpp
        test_options.cpp
        test_server_sessions.cpp
        test_auth_throttle.cpp
        test_pilot_seat.cpp
        test_server_tls.cpp
    LIBS kestrel_server kestrel_daemon kestrel_rllc_test_client kestrel_tls_test_client
    TIMEOUT 60)
