# kestrel_onboard_common: clock (header-only today) and whatever every onboard library shares.
add_library(kestrel_onboard_common INTERFACE)
add_library(kestrel::onboard_common ALIAS kestrel_onboard_common)
target_include_directories(kestrel_onboard_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
