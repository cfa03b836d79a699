# kestrel_widgets: the station's dumb views. They take plain values or Qt models and emit user
# intents; they know nothing of the network or of RLLC's codec (no kestrel::protocol here).
find_package(Qt6 REQUIRED COMPONENTS Widgets)

add_library(kestrel_widgets STATIC
    src/colour_legend.cpp
    src/connection_indicator.cpp
    src/device_table_model.cpp
    src/devices_view.cpp
    src/message_log_filter.cpp
    src/message_log_model.cpp
    src/message_log_tabs.cpp
    src/message_log_view.cpp
    src/rllc_console.cpp
    src/route_confirm_bar.cpp
    src/artificial_horizon.cpp
    src/height_colour_ramp.cpp
    src/height_slider.cpp
    src/map_point_layer.cpp
    src/map_route_layer.cpp
    src/map_toolbar.cpp
    src/map_transform.cpp
    src/map_view.cpp
    src/warning_lights.cpp
    include/kestrel/widgets/colour_legend.h
    include/kestrel/widgets/connection_indicator.h
    include/kestrel/widgets/device_table_model.h
    include/kestrel/widgets/devices_view.h
    include/kestrel/widgets/message_log_filter.h
    include/kestrel/widgets/message_log_model.h
    include/kestrel/widgets/message_log_tabs.h
    include/kestrel/widgets/message_log_view.h
    include/kestrel/widgets/rllc_console.h
    include/kestrel/widgets/route.h
    include/kestrel/widgets/route_confirm_bar.h
    include/kestrel/widgets/artificial_horizon.h
    include/kestrel/widgets/height_colour_ramp.h
    include/kestrel/widgets/height_slider.h
    include/kestrel/widgets/map_point_layer.h
    include/kestrel/widgets/map_route_layer.h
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

# The inspector's 3D view. kestrel_cloud_math: its pure maths (camera presets, picking,
# measuring) and cloud files, no Qt and no GL — tested without a display. kestrel_cloud_view:
# CloudView, VTK inside a Qt 6 QOpenGLWidget. Only VTK modules that need no Qt are named (Debian's
# VTK Qt module is built for Qt 5: TOOLCHAIN.md); VTK stays PRIVATE.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
add_library(kestrel_cloud_math STATIC
    src/cloud_camera.cpp
    src/cloud_pick.cpp
    src/cloud_file.cpp
    src/cloud_lod.cpp
    src/cloud_motion.cpp
    src/cloud_dose.cpp
    src/cloud_ellipsoid.cpp
    include/kestrel/widgets/cloud_camera.h
    include/kestrel/widgets/cloud_ellipsoid.h
    include/kestrel/widgets/cloud_dose.h
    include/kestrel/widgets/cloud_lod.h
    include/kestrel/widgets/cloud_motion.h
    include/kestrel/widgets/cloud_pick.h
    include/kestrel/widgets/cloud_file.h
)
add_library(kestrel::cloud_math ALIAS kestrel_cloud_math)
target_include_directories(kestrel_cloud_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_cloud_math PUBLIC Eigen3::Eigen PRIVATE nanoflann::nanoflann)
kestrel_warnings(kestrel_cloud_math)

find_package(Qt6 REQUIRED COMPONENTS OpenGL OpenGLWidgets)
# InteractionStyle is not named: it drags in VTK::mpi through FiltersExtraction, and CloudView
# does its own orbit / zoom / pan (cloud_camera.h).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingUI)
add_library(kestrel_cloud_view STATIC
    src/cloud_view.cpp
    src/cloud_view_appearance.cpp
    src/cloud_view_frame.cpp
    src/cloud_view_interaction.cpp
    src/cloud_view_overlays.cpp
    src/cloud_view_vtk.cpp
    src/cloud_view_vtk.h
    src/cloud_markers.cpp
    src/cloud_loader.cpp
    include/kestrel/widgets/cloud_view.h
    include/kestrel/widgets/cloud_markers.h
    include/kestrel/widgets/cloud_loader.h
)
add_library(kestrel::cloud_view ALIAS kestrel_cloud_view)
set_target_properties(kestrel_cloud_view PROPERTIES AUTOMOC ON)
target_link_libraries(kestrel_cloud_view
    PUBLIC kestrel::cloud_math kestrel::widgets Qt6::OpenGLWidgets Qt6::OpenGL
    PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
            VTK::RenderingUI)
# Without autoinit VTK's object factories stay empty and it silently renders nothing.
vtk_module_autoinit(TARGETS kestrel_cloud_view MODULES VTK::RenderingCore VTK::RenderingOpenGL2
                    VTK::RenderingUI)
kestrel_warnings(kestrel_cloud_view)
