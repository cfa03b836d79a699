# The architecture's dependency rules, checked on the linked binaries (ARCHITECTURE.md):
# the station never links Qt 5 (Debian's VTK Qt module and PCL pull it in), the onboard programs
# never link Qt at all.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_links.sh)
if(TARGET kestrel-station)
    add_test(NAME linkage.station_has_no_qt5
             COMMAND ${check} $<TARGET_FILE:kestrel-station> "libQt5" "libQt6Widgets")
endif()
if(TARGET kestrel-station)
    # PCL stays out of the station (it drags in Qt 5); the 3D view's VTK rendering is in.
    add_test(NAME linkage.station_has_no_pcl
             COMMAND ${check} $<TARGET_FILE:kestrel-station> "libpcl_" "libvtkRenderingOpenGL2")
endif()
foreach(tgt kestrel-onboard kestrel-tool)
    if(TARGET ${tgt})
        add_test(NAME linkage.${tgt}_has_no_qt COMMAND ${check} $<TARGET_FILE:${tgt}> "libQt[0-9]")
    endif()
endforeach()
get_property(link_tests DIRECTORY PROPERTY TESTS)
if(link_tests)
    set_tests_properties(${link_tests} PROPERTIES TIMEOUT 30 LABELS linkage)
endif()
