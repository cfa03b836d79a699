# kestrel_sim_env: the simulated environment — scenario files, geometry, ray casting (World) and
# the LiDAR model. VTK (mesh readers only, no Qt modules) is linked PRIVATE: nothing that links
# this library sees VTK.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS IOPLY IOGeometry CommonCore CommonDataModel)

add_library(kestrel_sim_env STATIC
    src/world.cpp
    src/box.cpp
    src/cylinder.cpp
    src/rectangle.cpp
    src/wedge.cpp
    src/capsule.cpp
    src/triangle.cpp
    src/shape_world.cpp
    src/mesh_loader.cpp
    src/scenario_parser.cpp
    src/scenario_loader.cpp
    src/build_world.cpp
    src/lidar.cpp
    src/sensor_models.cpp
)
add_library(kestrel::sim_env ALIAS kestrel_sim_env)
target_include_directories(kestrel_sim_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_sim_env
    PUBLIC kestrel::sensors Eigen3::Eigen
    PRIVATE VTK::IOPLY VTK::IOGeometry VTK::CommonCore VTK::CommonDataModel)
# Built-in scenarios: the source tree's folder, used when not installed (scenario.h; the
# installed folder is share/kestrel/scenarios, packaging/CMakeLists.txt).
target_compile_definitions(kestrel_sim_env PRIVATE
    KESTREL_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios")
set_target_properties(kestrel_sim_env PROPERTIES POSITION_INDEPENDENT_CODE ON)
kestrel_warnings(kestrel_sim_env)
