# kestrel_blackbox: the flight recorder (bounded queue + writer thread) on top of the log format
# in protocol/ (kestrel_blackbox_format). See include/kestrel/blackbox/recorder.h.
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(kestrel_blackbox STATIC src/recorder.cpp src/log_store.cpp src/log_verbs.cpp)
add_library(kestrel::blackbox ALIAS kestrel_blackbox)
target_include_directories(kestrel_blackbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_blackbox
    PUBLIC kestrel::blackbox_format kestrel::protocol kestrel::onboard_common kestrel::sensors
    PRIVATE Threads::Threads OpenSSL::Crypto)
kestrel_warnings(kestrel_blackbox)

# kestrel_blackbox_raw: the `raw` stream (--record-raw) replayed through the drivers' codecs —
# each device's byte stream, and the scans and IMU samples decoded again (raw_replay.h). For
# kestrel-tool (export, decode, slam-eval --from-raw) and the tests; the daemon does not need it.
add_library(kestrel_blackbox_raw STATIC src/raw_replay.cpp)
add_library(kestrel::blackbox_raw ALIAS kestrel_blackbox_raw)
target_include_directories(kestrel_blackbox_raw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_blackbox_raw
    PUBLIC kestrel::blackbox_format kestrel::driver_scip2 kestrel::driver_xbus)
kestrel_warnings(kestrel_blackbox_raw)
