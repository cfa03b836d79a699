# onboard/drivers/: one folder per device (ARCHITECTURE.md): a pure codec library (no I/O, fuzzed,
# unit-tested on byte vectors) and a thin Boost.Asio I/O part.
#   common/  shared by all: Result<T>, the I/O parts' time helpers (header-only)
#   scip2/  Hokuyo SCIP 2.0 LiDARs (UTM-30LX and family), USB-ACM serial and TCP
#   xbus/   XSens MTi orientation sensors (Xbus, MTData2)
#   srf02/  Devantech SRF02 sonar, serial mode
#   mavlink/ the flight controller's MAVLink 2 link: codec, serial/UDP I/O, the actuator
foreach(dir common scip2 xbus srf02 mavlink)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
