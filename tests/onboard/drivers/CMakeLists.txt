# Tests of the device drivers; one folder per device, as onboard/drivers/.
foreach(dir scip2 xbus srf02 mavlink)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
