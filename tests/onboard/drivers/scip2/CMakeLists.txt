# Tests of kestrel_driver_scip2: byte vectors built from the SCIP 2.0 specification's examples,
# round trips through the library's sensor-side encoder, synthetic time-stamp streams, and the
# handshake sequencer driven by encoded replies (no I/O).
kestrel_add_gtest(kestrel_driver_scip2_tests
    SOURCES
        test_encoding.cpp
        test_commands.cpp
        test_command_parser.cpp
        test_stream_decoder.cpp
        test_info.cpp
        test_scan.cpp
        test_time_filter.cpp
        test_handshake.cpp
        test_scan_replay.cpp
    LIBS kestrel::driver_scip2
    TIMEOUT 60
    LABELS drivers)

# kestrel_driver_scip2_io: Scip2Device against an emulated UTM-30LX (urg_emulator.h) on a
# pseudo-terminal and on a 127.0.0.1 TCP listener: handshake results, scans and their host times,
# ME, garbage and bad sums, stall and resume, a hardware-error status, a stream left running
# before QT, unplug and replug through a symlink, a missing path, a refused connection, steps
# outside AMIN..AMAX, QT at stop().
kestrel_add_gtest(kestrel_driver_scip2_io_tests
    SOURCES
        urg_emulator.cpp
        device_test.cpp
    LIBS kestrel::driver_scip2_io
    TIMEOUT 60
    LABELS drivers)
