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
)
add_library(kestrel::protocol ALIAS kestrel_protocol)
target_include_directories(kestrel_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_protocol PRIVATE OpenSSL::Crypto)
set_target_properties(kestrel_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
kestrel_warnings(kestrel_protocol)
