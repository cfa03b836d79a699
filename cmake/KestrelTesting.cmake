include(GoogleTest)

# Sanitizers make code several times slower (ASan+UBSan ~2-4x, TSan ~5-15x): every timeout given
# to kestrel_add_gtest / kestrel_test_timeout is multiplied by KESTREL_TEST_TIMEOUT_SCALE, so a
# test's TIMEOUT stays written for a normal build. Default: 3 with KESTREL_SANITIZE, else 1; the
# tsan preset sets 6.
if(KESTREL_SANITIZE)
    set(kestrel_default_timeout_scale 3)
else()
    set(kestrel_default_timeout_scale 1)
endif()
set(KESTREL_TEST_TIMEOUT_SCALE ${kestrel_default_timeout_scale} CACHE STRING
    "Whole-number factor applied to every test timeout (sanitizer builds run slower)")
if(NOT KESTREL_TEST_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "KESTREL_TEST_TIMEOUT_SCALE must be a whole number >= 1, "
                        "got '${KESTREL_TEST_TIMEOUT_SCALE}'")
endif()

# Sanitizer runtime options for every test added below (and the processes it starts, which
# inherit them): halt on the first report, and suppressions for findings in third-party libraries
# only (tests/sanitizers/*.supp, each entry says why). A ThreadSanitizer build is recognised by
# -fsanitize=thread in CMAKE_CXX_FLAGS (the tsan preset). One variable per build, so that the
# value never holds a ';' (it travels through gtest_discover_tests' PROPERTIES).
set(kestrel_test_environment)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
    set(kestrel_test_environment "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1 \
suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan.supp")
endif()

# kestrel_scaled_timeout(OUT seconds): seconds × KESTREL_TEST_TIMEOUT_SCALE.
function(kestrel_scaled_timeout out seconds)
    math(EXPR scaled "${seconds} * ${KESTREL_TEST_TIMEOUT_SCALE}")
    set(${out} ${scaled} PARENT_SCOPE)
endfunction()

# kestrel_test_timeout(TEST seconds): the scaled timeout for a test added with add_test().
function(kestrel_test_timeout test seconds)
    kestrel_scaled_timeout(scaled ${seconds})
    set_tests_properties(${test} PROPERTIES TIMEOUT ${scaled})
    if(kestrel_test_environment)
        set_tests_properties(${test} PROPERTIES ENVIRONMENT "${kestrel_test_environment}")
    endif()
endfunction()

# kestrel_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib... [TIMEOUT s] [LABELS l...])
# One GoogleTest executable; every TEST becomes its own ctest entry (discovered when ctest runs,
# not at build time), each with a timeout.
function(kestrel_add_gtest name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 60)
    endif()
    kestrel_scaled_timeout(ARG_TIMEOUT ${ARG_TIMEOUT})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    kestrel_warnings(${name})
    set(environment)
    if(kestrel_test_environment)
        set(environment ENVIRONMENT "${kestrel_test_environment}")
    endif()
    gtest_discover_tests(${name}
        DISCOVERY_MODE PRE_TEST
        PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" ${environment}
        EXTRA_ARGS --gtest_color=no)
endfunction()
