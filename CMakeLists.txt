cmake_minimum_required(VERSION 3.25)
project(Kestrel VERSION 0.1.0 LANGUAGES CXX)

# Kestrel: the onboard daemon (kestrel-onboard, no Qt) and the Qt 6 ground station
# (kestrel-station), talking RLLC. See README.md and ../shared/ARCHITECTURE.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KestrelWarnings)

# Parts can be switched off, e.g. to build only the daemon on the vehicle.
option(KESTREL_BUILD_ONBOARD "Build kestrel-onboard and its libraries" ON)
# OFF: the installed kestrel-onboard is the flight build, without the simulator (and so without
# VTK); kestrel-onboard-nosim is that build in every configuration (the linkage tests check it).
option(KESTREL_ONBOARD_SIM "kestrel-onboard includes the built-in simulator (--sim)" ON)
option(KESTREL_BUILD_STATION "Build kestrel-station and the Qt widgets" ON)
option(KESTREL_BUILD_TESTS "Build the test suite" ON)
option(KESTREL_BUILD_BENCH "Build the benchmarks" ON)
option(KESTREL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KESTREL_FUZZ "Build tests/fuzz as libFuzzer executables (clang; preset fuzz)" OFF)

if(KESTREL_FUZZ)
    # Coverage feedback for libFuzzer in every library the targets link; the targets add
    # -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(KESTREL_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
    # Debian's PCL was built with other Eigen allocation settings (TOOLCHAIN.md).
    add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# Where the shared data (the Freiburg logs) lies; tests that need it skip without it.
set(KESTREL_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder")

if(KESTREL_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
endif()

add_subdirectory(protocol)
if(KESTREL_BUILD_ONBOARD)
    add_subdirectory(onboard)
endif()
if(KESTREL_BUILD_STATION)
    # The station projects scans with the frames of onboard/sensors (header-only).
    if(NOT KESTREL_BUILD_ONBOARD)
        add_subdirectory(onboard/sensors)
    endif()
    add_subdirectory(widgets)
    add_subdirectory(app)
endif()
# Install rules and the Debian packages (README.md, "Installing on a vehicle").
add_subdirectory(packaging)
include(KestrelPackaging)
if(KESTREL_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(KESTREL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()

# Every benchmark lands in build/bench/, where `./kestrel bench` finds and runs them.
foreach(bench sim_env_bench kestrel_sim_physics_bench bench_blackbox bench_recorder map_view_bench
              drivers_bench)
    if(TARGET ${bench})
        set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    endif()
endforeach()
