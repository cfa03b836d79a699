# Run by `cmake --install` and by CPack for the onboard component: the systemd unit and its config
# file, with the paths of the prefix chosen at install time (CPack installs into /usr, a hand
# install wherever --prefix says), which configure time cannot know.
# In: KESTREL_PACKAGING_DIR (packaging/), KESTREL_UNIT_OUT (the folder the unit is written to).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(KESTREL_CONFDIR /etc/kestrel)  # Debian's place for /usr's configuration
else()
    set(KESTREL_CONFDIR ${CMAKE_INSTALL_PREFIX}/etc/kestrel)
endif()
set(KESTREL_BINDIR ${CMAKE_INSTALL_PREFIX}/bin)
set(KESTREL_DOCDIR ${CMAKE_INSTALL_PREFIX}/share/doc/kestrel-onboard)
configure_file(${KESTREL_PACKAGING_DIR}/systemd/kestrel-onboard.service.in
               ${KESTREL_UNIT_OUT}/kestrel-onboard.service @ONLY)
# file(INSTALL) honours DESTDIR and records the files in install_manifest.txt, as install() does.
file(INSTALL DESTINATION ${CMAKE_INSTALL_PREFIX}/lib/systemd/system TYPE FILE
     FILES ${KESTREL_UNIT_OUT}/kestrel-onboard.service)
file(INSTALL DESTINATION ${KESTREL_CONFDIR} TYPE FILE
     FILES ${KESTREL_PACKAGING_DIR}/config/onboard.conf)
