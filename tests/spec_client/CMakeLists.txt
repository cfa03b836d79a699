# A client written only from protocol/RLLC.md (Python standard library) against the real daemon.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(TARGET kestrel-onboard)
    add_test(NAME spec_client.python_client_from_the_spec
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rllc_spec_client.py
                     $<TARGET_FILE:kestrel-onboard>)
    set_tests_properties(spec_client.python_client_from_the_spec PROPERTIES TIMEOUT 60
                         LABELS integration)
endif()
