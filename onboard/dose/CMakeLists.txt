# kestrel_dose: radiation sources located from dose readings and the vehicle's positions — the
# shield map (2.5D columns from LiDAR returns) and the maximum-likelihood source fit (Ceres).
# Pure: no I/O, no threads. README.md.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
add_library(kestrel_dose STATIC
    src/dose_model.cpp
    src/shield_map.cpp
    src/source_fit.cpp
)
add_library(kestrel::dose ALIAS kestrel_dose)
target_include_directories(kestrel_dose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_dose PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres)
kestrel_warnings(kestrel_dose)
