# kestrel_onboard_common: the injected clock (header-only), shared by the onboard libraries.
add_library(kestrel_onboard_common INTERFACE)
add_library(kestrel::onboard_common ALIAS kestrel_onboard_common)
target_include_directories(kestrel_onboard_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# kestrel_onboard_json: json_figure.h, the JSON writers' shared rules (NaN as null), over
# nlohmann-json; a target of its own so that the libraries that write no JSON do not need it.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(kestrel_onboard_json INTERFACE)
add_library(kestrel::onboard_json ALIAS kestrel_onboard_json)
target_link_libraries(kestrel_onboard_json INTERFACE kestrel_onboard_common
    nlohmann_json::nlohmann_json)
