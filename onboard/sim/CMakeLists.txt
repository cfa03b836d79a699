# The built-in simulator, in two libraries:
#   environment/  kestrel_sim_env: scenario files, geometry, ray casting (World), LiDAR model
#   physics/      kestrel_sim: vehicle dynamics, IMU/sonar/baro/dosimeter models, faults,
#                 ground truth, and the Simulator that steps it all on an injected clock
#   devices/      kestrel_sim_devices: the sensor side of the UTM-30LX, MTi and SRF02 (pure models
#                 speaking the real byte protocols, byte-level faults) behind pseudo-terminals and
#                 a TCP listener, so the real drivers can talk to the simulator
foreach(dir environment physics devices)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
