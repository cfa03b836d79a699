kestrel_add_gtest(test_onboard_cli
    SOURCES
        test_nearest_option.cpp
        test_parse_arguments.cpp
    LIBS kestrel::cli
    TIMEOUT 30)
