# Tests of the onboard libraries; one folder per library.
foreach(dir cli sensors server daemon drivers sim slam planning control mission safety blackbox cloud dose tool)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
