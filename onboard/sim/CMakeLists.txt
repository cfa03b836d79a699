# The built-in simulator, in two libraries:
#   environment/  kestrel_sim_env: scenario files, geometry, ray casting (World), LiDAR model
#   physics/      kestrel_sim: vehicle dynamics, IMU/sonar/baro/dosimeter models, faults,
#                 ground truth, and the Simulator that steps it all on an injected clock
foreach(dir environment physics)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
