kestrel_add_gtest(test_protocol
    SOURCES
        test_message.cpp
        test_numbers.cpp
        test_line_framer.cpp
        test_handshake.cpp
        test_key_file.cpp
        test_telemetry.cpp
        test_spec_table.cpp
        test_stream_codec.cpp
        test_route_line.cpp
        test_percentile.cpp
    LIBS kestrel::protocol
    TIMEOUT 30)
target_compile_definitions(test_protocol PRIVATE
    KESTREL_RLLC_SPEC="${PROJECT_SOURCE_DIR}/protocol/RLLC.md")
add_subdirectory(blackbox)
