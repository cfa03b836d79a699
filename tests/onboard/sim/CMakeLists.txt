# Tests of the simulator's libraries: environment (kestrel_sim_env), physics (kestrel_sim) and the
# device emulators (kestrel_sim_devices).
foreach(dir environment physics devices)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
