# kestrel_driver_common: what every driver shares, header-only — Result<T> (a value or a precise
# error; the codecs never throw on input) and the I/O parts' time helpers.
add_library(kestrel_driver_common INTERFACE)
add_library(kestrel::driver_common ALIAS kestrel_driver_common)
target_include_directories(kestrel_driver_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
