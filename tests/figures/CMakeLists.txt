# scripts/figures.py: every headline figure of the README against its target.
# - figures_self_test (default suite, < 1 s): the script's target checks and table rendering.
# - figures (label `figures`, `ctest -L figures`): the whole measurement, about 20 minutes on
#   the project's 2-core machine (30 flights, the Freiburg logs, bench-slam's 60 s and 900 s runs,
#   the load test), so `./kestrel test` leaves it out (-LE '^figures$'). It reads the Freiburg logs
#   from KESTREL_SHARED_DIR (../shared beside the checkout, as in CI) and writes
#   build/figures/figures.{json,md}.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME figures_self_test
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/figures.py --self-test)
set_tests_properties(figures_self_test PROPERTIES TIMEOUT 30)
if(TARGET kestrel-onboard AND TARGET kestrel-tool)
    add_test(NAME figures
             COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/figures.py
                     --bin $<TARGET_FILE_DIR:kestrel-onboard> --data ${KESTREL_SHARED_DIR}
                     --out ${CMAKE_BINARY_DIR}/figures)
    set_tests_properties(figures PROPERTIES LABELS figures TIMEOUT 7200 RUN_SERIAL TRUE)
endif()
