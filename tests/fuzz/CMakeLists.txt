# Fuzz targets for the parsers that read hostile or foreign input (ARCHITECTURE.md: tests/fuzz).
#
#   KESTREL_FUZZ=ON  (clang, preset `fuzz`): libFuzzer executables fuzz_<name>; scripts/fuzz.sh
#                    runs each for N minutes under ASan+UBSan with tests/fuzz/corpus/<name>/.
#   otherwise        (GCC, CI): the same targets linked with replay_main.cpp and registered with
#                    ctest as fuzz_replay_<name>: every corpus and regression input, once.
# Findings are fixed and their input kept in tests/fuzz/regressions/<name>/.
set(KESTREL_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(kestrel_fuzz_target name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    set(target fuzz_${name})
    if(KESTREL_FUZZ)
        add_executable(${target} ${target}.cpp)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(${target} ${target}.cpp replay_main.cpp)
        add_test(NAME fuzz_replay_${name}
                 COMMAND ${target} ${KESTREL_FUZZ_DIR}/corpus/${name}
                         ${KESTREL_FUZZ_DIR}/regressions/${name})
        kestrel_test_timeout(fuzz_replay_${name} 60)
    endif()
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS})
    kestrel_warnings(${target})
endfunction()

kestrel_fuzz_target(rllc LIBS kestrel::protocol)
kestrel_fuzz_target(blackbox LIBS kestrel::blackbox_format)
kestrel_fuzz_target(mission LIBS kestrel::mission)
kestrel_fuzz_target(scenario LIBS kestrel::sim_env)
kestrel_fuzz_target(carmen LIBS kestrel::slam)
kestrel_fuzz_target(xbus LIBS kestrel::driver_xbus)
kestrel_fuzz_target(srf02 LIBS kestrel::driver_srf02)
kestrel_fuzz_target(scip2 LIBS kestrel::driver_scip2)
kestrel_fuzz_target(mavlink LIBS kestrel::driver_mavlink)
