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
    include/kestrel/widgets/connection_indicator.h
    include/kestrel/widgets/message_log_filter.h
    include/kestrel/widgets/message_log_model.h
    include/kestrel/widgets/message_log_tabs.h
    include/kestrel/widgets/message_log_view.h
    include/kestrel/widgets/rllc_console.h
)
add_library(kestrel::widgets ALIAS kestrel_widgets)
set_target_properties(kestrel_widgets PROPERTIES AUTOMOC ON)
target_include_directories(kestrel_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_widgets PUBLIC Qt6::Widgets)
kestrel_warnings(kestrel_widgets)
