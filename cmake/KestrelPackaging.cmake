# CPack: Debian packages, one per install component (packaging/CMakeLists.txt says which files
# each holds). `cpack -G DEB` in a build tree, or `cmake --build <dir> --target package`;
# README.md, "Installing on a vehicle".
#   kestrel-onboard  the daemon, its systemd unit, config file, udev rules, maintainer scripts
#   kestrel-tool     the offline tool
#   kestrel-data     scenarios and missions (Architecture: all)
#   kestrel-station  the ground station
# Dependencies on Debian's libraries come from the binaries themselves (dpkg-shlibdeps): a build
# with KESTREL_ONBOARD_SIM=OFF links neither VTK nor Qt into kestrel-onboard, so the package
# depends on neither (tests/packaging checks the Depends line).

set(KESTREL_PACKAGE_CONTACT "Kestrel developers <kestrel@example.org>" CACHE STRING
    "The Maintainer field of the Debian packages")
set(KESTREL_PACKAGE_RELEASE 1 CACHE STRING "The Debian revision of the packages (VERSION-RELEASE)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kestrel)
set(CPACK_PACKAGE_VENDOR Kestrel)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${KESTREL_PACKAGE_CONTACT}")
# Debian's prefix: the unit's paths and /etc/kestrel follow it (packaging/install_unit.cmake).
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Release binaries without their debug information (170 MB -> a tenth for the daemon); a
# RelWithDebInfo build tree keeps the unstripped ones.
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION-RELEASE_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_RELEASE ${KESTREL_PACKAGE_RELEASE})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# CPACK_COMPONENT_<C>_DEPENDS become "Depends: kestrel-data (= VERSION-RELEASE)".
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)

set(kestrel_components)
if(TARGET kestrel-onboard)
    list(APPEND kestrel_components onboard)
    set(CPACK_DEBIAN_ONBOARD_PACKAGE_NAME kestrel-onboard)
    # adduser: the postinst creates the daemon's user.
    set(CPACK_DEBIAN_ONBOARD_PACKAGE_DEPENDS adduser)
    set(CPACK_DEBIAN_ONBOARD_PACKAGE_SUGGESTS kestrel-tool)
    set(kestrel_conffiles ${CMAKE_CURRENT_BINARY_DIR}/packaging/conffiles)
    file(WRITE ${kestrel_conffiles} "/etc/kestrel/onboard.conf\n")
    set(kestrel_scripts ${PROJECT_SOURCE_DIR}/packaging/debian)
    set(CPACK_DEBIAN_ONBOARD_PACKAGE_CONTROL_EXTRA
        ${kestrel_scripts}/postinst ${kestrel_scripts}/prerm ${kestrel_scripts}/postrm
        ${kestrel_conffiles})
    set(CPACK_DEBIAN_ONBOARD_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
endif()
if(TARGET kestrel-tool)
    list(APPEND kestrel_components tool)
    set(CPACK_DEBIAN_TOOL_PACKAGE_NAME kestrel-tool)
endif()
list(APPEND kestrel_components data)
set(CPACK_DEBIAN_DATA_PACKAGE_NAME kestrel-data)
set(CPACK_DEBIAN_DATA_PACKAGE_ARCHITECTURE all)
if(TARGET kestrel-station)
    list(APPEND kestrel_components station)
    set(CPACK_DEBIAN_STATION_PACKAGE_NAME kestrel-station)
    # --sim starts kestrel-onboard, post-processing runs kestrel-tool, both beside the station.
    set(CPACK_DEBIAN_STATION_PACKAGE_RECOMMENDS "kestrel-onboard, kestrel-tool")
endif()
set(CPACK_COMPONENTS_ALL ${kestrel_components})

include(CPack)

# Descriptions: the first line is Debian's synopsis (CPack indents the rest).
# The flight build (KESTREL_ONBOARD_SIM=OFF) needs no scenarios; the simulator's build does.
set(kestrel_onboard_depends)
if(KESTREL_ONBOARD_SIM)
    set(kestrel_onboard_depends DEPENDS data)
endif()
cpack_add_component(onboard DISPLAY_NAME "kestrel-onboard" ${kestrel_onboard_depends}
    DESCRIPTION "Kestrel onboard daemon for the vehicle's companion computer
Sensors (Hokuyo SCIP 2.0, XSens Xbus, SRF02), SLAM, estimator, planner, control, safety
and a crash-safe black box, serving the RLLC protocol to the ground station. Includes a
systemd unit (kestrel-onboard.service, options in /etc/kestrel/onboard.conf) and udev rules
that name the devices /dev/kestrel-lidar, -imu, -sonar and -fc.")
cpack_add_component(tool DISPLAY_NAME "kestrel-tool" DEPENDS data
    DESCRIPTION "Kestrel offline tool
Simulated scans, SLAM evaluation, black-box log inspection and export, dense
post-processing, cloud comparison, device capture decoding and device emulators.")
cpack_add_component(data DISPLAY_NAME "kestrel-data"
    DESCRIPTION "Kestrel scenarios and missions
The simulator's built-in scenarios with their meshes, and the mission scripts, in
/usr/share/kestrel.")
cpack_add_component(station DISPLAY_NAME "kestrel-station"
    DESCRIPTION "Kestrel ground station (Qt 6)
The operator's and the inspector's window on a Kestrel vehicle over RLLC: instruments,
map, messages, console, gamepad, 3D clouds, flight-log replay and mission reports.")
