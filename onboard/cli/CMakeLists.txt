# kestrel_cli: the command-line conventions shared by kestrel-onboard and kestrel-tool over CLI11
# (parse_arguments.h: one call that turns CLI11's outcome into run / help / one error line;
# nearest_option.h: "did you mean --speed?", which CLI11 2.1 does not offer).
find_package(CLI11 CONFIG REQUIRED)
add_library(kestrel_cli STATIC src/nearest_option.cpp src/parse_arguments.cpp)
add_library(kestrel::cli ALIAS kestrel_cli)
target_include_directories(kestrel_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_cli PUBLIC CLI11::CLI11)
kestrel_warnings(kestrel_cli)
