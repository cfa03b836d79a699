# kestrel_driver_mavlink: CRC vectors, CRC_EXTRA computed from every message's field list against
# the published value, wire order and round trips of every message, v2 truncation and
# zero-extension, MAVLink 1 reading (a published HEARTBEAT frame), the stream decoder on split,
# merged, damaged and unknown input, and MAVLink 2 signing (sign, verify, tamper, replay, key
# files).
kestrel_add_gtest(mavlink_test
    SOURCES
        crc_test.cpp
        messages_test.cpp
        frame_test.cpp
        stream_decoder_test.cpp
        signing_test.cpp
    LIBS kestrel::driver_mavlink
    TIMEOUT 60)
