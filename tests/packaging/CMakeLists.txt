# The Debian packages from this build tree: built with cpack, unpacked into a scratch root, the
# unit and udev rules checked, the installed daemon started from there (check_packages.py).
# Label `packaging`: `ctest -L packaging`. It reads the installed programs, so it runs after a
# complete build, like every test; about a minute here (stripping and compressing the programs).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(TARGET kestrel-onboard AND TARGET kestrel-tool)
    if(TARGET kestrel-station)
        set(kestrel_station_built ON)
    else()
        set(kestrel_station_built OFF)
    endif()
    if(KESTREL_ONBOARD_SIM)
        set(kestrel_sim_built ON)
    else()
        set(kestrel_sim_built OFF)
    endif()
    add_test(NAME packaging.debian_packages_install_and_run
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_packages.py
                     --build-dir ${CMAKE_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
                     --cpack ${CMAKE_CPACK_COMMAND} --scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch
                     --version ${PROJECT_VERSION} --release ${KESTREL_PACKAGE_RELEASE}
                     --sim ${kestrel_sim_built} --station ${kestrel_station_built})
    set_tests_properties(packaging.debian_packages_install_and_run PROPERTIES
                         LABELS packaging SKIP_RETURN_CODE 77)
    kestrel_test_timeout(packaging.debian_packages_install_and_run 300)
endif()
