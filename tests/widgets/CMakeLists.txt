# QtTest executables for widgets/, offscreen.
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)

function(kestrel_add_widgets_test name)
    add_executable(${name} ${ARGN})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE kestrel::widgets Qt6::Test)
    kestrel_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 60 ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endfunction()

kestrel_add_widgets_test(widgets_rllc_console tst_rllc_console.cpp)
kestrel_add_widgets_test(widgets_message_log tst_message_log.cpp)
kestrel_add_widgets_test(widgets_map_transform tst_map_transform.cpp)
kestrel_add_widgets_test(widgets_artificial_horizon tst_artificial_horizon.cpp)
kestrel_add_widgets_test(widgets_height_slider tst_height_slider.cpp)
kestrel_add_widgets_test(widgets_warning_lights tst_warning_lights.cpp)
kestrel_add_widgets_test(widgets_map_view tst_map_view.cpp)
kestrel_add_widgets_test(widgets_map_route_layer tst_map_route_layer.cpp)
kestrel_add_widgets_test(widgets_colour_legend tst_colour_legend.cpp)
kestrel_add_widgets_test(widgets_devices_view tst_devices_view.cpp)
kestrel_add_widgets_test(widgets_cloud_loader tst_cloud_loader.cpp)
target_link_libraries(widgets_cloud_loader PRIVATE kestrel::cloud_view)

# The 3D cloud view: its maths without GL (GoogleTest), and the widget rendered by VTK with pixel
# probes — under Xvfb, as Qt's offscreen platform has no OpenGL (TOOLCHAIN.md); it skips itself
# when run on offscreen.
kestrel_add_gtest(widgets_cloud_math SOURCES tst_cloud_camera.cpp tst_cloud_pick.cpp tst_cloud_lod.cpp
                  tst_cloud_motion.cpp tst_cloud_dose.cpp tst_cloud_ellipsoid.cpp
                  LIBS kestrel::cloud_math)
add_executable(widgets_cloud_view tst_cloud_view.cpp)
set_target_properties(widgets_cloud_view PROPERTIES AUTOMOC ON)
target_link_libraries(widgets_cloud_view PRIVATE kestrel::cloud_view Qt6::Test)
kestrel_warnings(widgets_cloud_view)
find_program(KESTREL_XVFB_RUN xvfb-run)
if(KESTREL_XVFB_RUN)
    add_test(NAME widgets_cloud_view
             COMMAND ${KESTREL_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
                     $<TARGET_FILE:widgets_cloud_view>)
    set_tests_properties(widgets_cloud_view PROPERTIES TIMEOUT 60 ENVIRONMENT QT_QPA_PLATFORM=xcb)
    # Under Xvfb, heap blocks that libraries unloaded at exit (dlclose) still referenced are
    # reported as leaks from "<unknown module>", which no suppression can name (with dlclose a
    # no-op none is left): no leak check here; ASan and UBSan stay on.
    kestrel_asan_options(widgets_cloud_view "detect_leaks=0")
else()
    add_test(NAME widgets_cloud_view COMMAND widgets_cloud_view)
    set_tests_properties(widgets_cloud_view PROPERTIES TIMEOUT 60
                         ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
