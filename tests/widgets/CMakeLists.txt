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
