# kestrel_sensors: the sample types every sensor source produces, their frames, SensorSource, Actuator
# (header-only).
add_library(kestrel_sensors INTERFACE)
add_library(kestrel::sensors ALIAS kestrel_sensors)
target_include_directories(kestrel_sensors INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# frames.h: the attitude rotation and beam geometry, on Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(kestrel_sensors INTERFACE Eigen3::Eigen)
