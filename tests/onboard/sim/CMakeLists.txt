# Tests of the simulator's two libraries: environment (kestrel_sim_env) and physics (kestrel_sim).
foreach(dir environment physics)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
