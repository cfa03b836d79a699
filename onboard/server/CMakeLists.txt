# kestrel_server: the RLLC server of kestrel-onboard — sessions (handshake, roles, bounded output
# queues), command dispatch, TEL broadcast, messenger, logging. Boost.Asio, one I/O thread;
# optional TLS (Boost.Asio SSL over OpenSSL 3).
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(OpenSSL 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(kestrel_server STATIC
    src/log.cpp
    src/component_registry.cpp
    src/command_dispatcher.cpp
    src/write_queue.cpp
    src/rate_meter.cpp
    src/messenger.cpp
    src/auth_throttle.cpp
    src/pilot_seat.cpp
    src/transport.cpp
    src/tls_identity.cpp
    src/session.cpp
    src/server.cpp
    src/telemetry_broadcaster.cpp
)
add_library(kestrel::server ALIAS kestrel_server)
target_include_directories(kestrel_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_server
    PUBLIC kestrel::protocol kestrel::onboard_common Boost::system OpenSSL::SSL OpenSSL::Crypto
           Threads::Threads)
# One I/O thread only: no need for Asio's internal locking beyond the defaults.
target_compile_definitions(kestrel_server PUBLIC BOOST_ASIO_NO_DEPRECATED)
kestrel_warnings(kestrel_server)
