# kestrel_sensors: the sample types every sensor source produces, SensorSource, Actuator
# (header-only).
add_library(kestrel_sensors INTERFACE)
add_library(kestrel::sensors ALIAS kestrel_sensors)
target_include_directories(kestrel_sensors INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
