# kestrel_protocol: RLLC (messages, parser, formatter, handshake, key files). Pure C++ + OpenSSL.
# Never depends on Qt, onboard/ or app/.
find_package(OpenSSL REQUIRED)

add_library(kestrel_protocol STATIC
    src/message.cpp
    src/verbs.cpp
    src/line_framer.cpp
    src/handshake.cpp
    src/key_file.cpp
    src/telemetry.cpp
    src/stream_codec.cpp
    src/route_line.cpp
)
add_library(kestrel::protocol ALIAS kestrel_protocol)
target_include_directories(kestrel_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_protocol PRIVATE OpenSSL::Crypto)
set_target_properties(kestrel_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
kestrel_warnings(kestrel_protocol)

# kestrel_blackbox_format: the black-box log format (BLACKBOX.md) — record types, writer, reader.
# Separate from kestrel_protocol so that only what reads or writes logs links SQLite.
find_package(SQLite3 REQUIRED)
add_library(kestrel_blackbox_format STATIC
    src/blackbox/records.cpp
    src/blackbox/log_format.cpp
    src/blackbox/wal_scan.cpp
    src/blackbox/log_writer.cpp
    src/blackbox/log_reader.cpp
    src/blackbox/log_finish.cpp
    src/blackbox/failsafe_episodes.cpp
)
add_library(kestrel::blackbox_format ALIAS kestrel_blackbox_format)
target_include_directories(kestrel_blackbox_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_blackbox_format PRIVATE SQLite::SQLite3)
set_target_properties(kestrel_blackbox_format PROPERTIES POSITION_INDEPENDENT_CODE ON)
kestrel_warnings(kestrel_blackbox_format)
