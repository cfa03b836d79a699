find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)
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
        tls_test_client.cpp
    LIBS kestrel_server kestrel_daemon kestrel_rllc_test_client OpenSSL::SSL OpenSSL::Crypto
    TIMEOUT 60)
