# onboard/: kestrel-onboard and its libraries. No Qt, ever (checked by tests/linkage).
#   cli/     the command-line conventions over CLI11 (kestrel::cli): --help, "did you mean"
#   common/  the injected clock (kestrel::onboard_common); json_figure.h (NaN as null) for
#            the JSON writers (kestrel::onboard_json)
#   sensors/ sample types (LiDAR scan, IMU, sonar, baro, dose, battery), their frames (frames.h:
#            the Z-Y-X attitude, angle wrapping, beam geometry), SensorSource, Actuator
#   drivers/ one folder per real device: a pure codec and its Boost.Asio I/O
#   sim/     the built-in simulator (scenarios, dynamics, sensors, ground truth)
#   slam/    scan projection, SLAM engines (thesis, kestrel), CARMEN parser, relation metric
#   planning/ the free-space map and routes around obstacles (A*)
#   control/ height, estimator, motion planner, controllers, PieEye
#   mission/ mission scripts and their runner
#   safety/  sensor watchdogs and failsafes (Table 5.2), pre-flight checklist, battery monitor,
#            the sensor-frame guard
#   blackbox/ the flight recorder (SQLite) and its log format
#   server/  RLLC server (Boost.Asio): sessions, roles, broadcast, command dispatch, logging
#   daemon/  kestrel-onboard's main and wiring
#   cloud/   inspection clouds: PLY/PCD I/O and comparing two inspections (PCL, offline only)
#   dose/    radiation sources located from a flight's dose readings (Ceres; offline only)
#   tool/    kestrel-tool, offline commands
foreach(dir common cli sensors drivers sim slam planning control mission safety blackbox cloud dose server daemon tool)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
