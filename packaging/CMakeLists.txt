# What `cmake --install` puts where, and in which Debian package (component) it goes; the CPack
# settings are cmake/KestrelPackaging.cmake. README.md, "Installing on a vehicle".
#   onboard  kestrel-onboard, its systemd unit, config file and udev rules    -> kestrel-onboard
#   tool     kestrel-tool                                                     -> kestrel-tool
#   data     scenarios (with their meshes) and missions: share/kestrel        -> kestrel-data
#   station  kestrel-station (its translations are compiled into it)          -> kestrel-station
# Installed programs find share/kestrel from their own path (../share/kestrel/scenarios,
# onboard/sim/environment/src/scenario_loader.cpp); the build tree falls back to the sources.

if(TARGET kestrel-onboard)
    install(TARGETS kestrel-onboard RUNTIME DESTINATION bin COMPONENT onboard)
    install(CODE "set(KESTREL_PACKAGING_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\")
                  set(KESTREL_UNIT_OUT \"${CMAKE_CURRENT_BINARY_DIR}\")
                  include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_unit.cmake\")"
            COMPONENT onboard)
    install(FILES udev/99-kestrel.rules DESTINATION lib/udev/rules.d COMPONENT onboard)
    install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/protocol/RLLC.md
                  ${PROJECT_SOURCE_DIR}/protocol/BLACKBOX.md ${PROJECT_SOURCE_DIR}/protocol/SECURITY.md
                  ${PROJECT_SOURCE_DIR}/onboard/daemon/FAULTS.md
            DESTINATION share/doc/kestrel-onboard COMPONENT onboard)
endif()

if(TARGET kestrel-tool)
    install(TARGETS kestrel-tool RUNTIME DESTINATION bin COMPONENT tool)
    install(FILES ${PROJECT_SOURCE_DIR}/protocol/BLACKBOX.md
            DESTINATION share/doc/kestrel-tool COMPONENT tool)
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/
        DESTINATION share/kestrel/scenarios COMPONENT data
        FILES_MATCHING PATTERN "*.scn" PATTERN "*.md" PATTERN "*.stl" PATTERN "*.obj"
        PATTERN "*.ply")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/missions/
        DESTINATION share/kestrel/missions COMPONENT data FILES_MATCHING PATTERN "*.rllc")

if(TARGET kestrel-station)
    install(TARGETS kestrel-station RUNTIME DESTINATION bin COMPONENT station)
    install(FILES ${PROJECT_SOURCE_DIR}/app/README.md ${PROJECT_SOURCE_DIR}/protocol/RLLC.md
            DESTINATION share/doc/kestrel-station COMPONENT station)
endif()
