# kestrel_widgets: the station's dumb views. They take plain values or Qt models and emit user
# intents; they know nothing of the network or of RLLC's codec (no kestrel::protocol here).
find_package(Qt6 REQUIRED COMPONENTS Widgets)

add_library(kestrel_widgets STATIC
    src/connection_indicator.cpp
    src/message_log_filter.cpp
    src/message_log_model.cpp
    src/message_log_tabs.cpp
    src/message_log_view.cpp
    src/rllc_console.cpp
    src/artificial_horizon.cpp
    src/height_colour_ramp.cpp
    src/height_slider.cpp
    src/map_point_layer.cpp
    src/map_toolbar.cpp
    src/map_transform.cpp
    src/map_view.cpp
    src/warning_lights.cpp
    include/kestrel/widgets/connection_indicator.h
    include/kestrel/widgets/message_log_filter.h
    include/kestrel/widgets/message_log_model.h
    include/kestrel/widgets/message_log_tabs.h
    include/kestrel/widgets/message_log_view.h
    include/kestrel/widgets/rllc_console.h
    include/kestrel/widgets/artificial_horizon.h
    include/kestrel/widgets/height_colour_ramp.h
    include/kestrel/widgets/height_slider.h
    include/kestrel/widgets/map_point_layer.h
    include/kestrel/widgets/map_toolbar.h
    include/kestrel/widgets/map_transform.h
    include/kestrel/widgets/map_view.h
    include/kestrel/widgets/warning_lights.h
)
add_library(kestrel::widgets ALIAS kestrel_widgets)
set_target_properties(kestrel_widgets PROPERTIES AUTOMOC ON)
target_include_directories(kestrel_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_widgets PUBLIC Qt6::Widgets)
kestrel_warnings(kestrel_widgets)
