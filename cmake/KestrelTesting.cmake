include(GoogleTest)

# kestrel_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib... [TIMEOUT s] [LABELS l...])
# One GoogleTest executable; every TEST becomes its own ctest entry (discovered when ctest runs,
# not at build time), each with a timeout.
function(kestrel_add_gtest name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 60)
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    kestrel_warnings(${name})
    gtest_discover_tests(${name}
        DISCOVERY_MODE PRE_TEST
        PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
        EXTRA_ARGS --gtest_color=no)
endfunction()
