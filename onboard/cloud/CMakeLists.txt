# kestrel_cloud: offline operations on inspection clouds — reading and writing PLY / PCD with PCL,
# and comparing two inspections (ICP alignment, octree change detection, Euclidean clustering).
# PCL stays inside this library (PRIVATE; its headers in two .cpp files only). PCL is found with
# VTK disabled: asking for PCL's io or registration otherwise makes it look for VTK's Qt 5 module
# (TOOLCHAIN.md). Nothing of the station links this.
find_package(Eigen3 REQUIRED NO_MODULE)
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree octree search registration segmentation
             filters)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)

add_library(kestrel_cloud STATIC
    src/cloud_diff.cpp
    src/cloud_io.cpp
    src/cluster_moves.cpp
    src/visibility_map.cpp
    include/kestrel/cloud/cloud_diff.h
    include/kestrel/cloud/cluster_moves.h
    include/kestrel/cloud/cloud_io.h
    include/kestrel/cloud/visibility_map.h
)
add_library(kestrel::cloud ALIAS kestrel_cloud)
target_include_directories(kestrel_cloud PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(kestrel_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(kestrel_cloud PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(kestrel_cloud PUBLIC Eigen3::Eigen
    PRIVATE pcl_common pcl_io pcl_kdtree pcl_octree pcl_search pcl_registration pcl_segmentation
            pcl_filters)
kestrel_warnings(kestrel_cloud)
# GCC 12 false positive inside Eigen::umeyama (instantiated by PCL's SVD-based ICP): an SSE load
# of a 3-float vector reported as "partly outside array bounds". Only this file, only this warning.
set_source_files_properties(src/cloud_diff.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
