# Installation layout and the Debian package.
#   cmake --install build            → /usr/bin/motiond, /lib/systemd/system/motiond.service,
#                                      /etc/motiond/motiond.yaml, docs in /usr/share/doc/motiond
#   cpack --config build/CPackConfig.cmake -G DEB   → motiond_<version>_<arch>.deb
# The unit and the config have fixed, absolute places because systemd and the unit's
# ExecStart look there, whatever the prefix.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix" FORCE)
endif()

install(TARGETS motiond RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/systemd/motiond.service DESTINATION /lib/systemd/system)
install(FILES ${PROJECT_SOURCE_DIR}/config/motiond.yaml DESTINATION /etc/motiond)
install(FILES ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/systemd/motiond.service.d/cpu-affinity.conf.example
        DESTINATION share/doc/motiond)

set(CPACK_PACKAGE_NAME motiond)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "motiond maintainers <motiond@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "hard-real-time multi-axis motion controller daemon")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
# postinst creates the system user and starts nothing: enabling a motion controller is the
# operator's decision. conffiles keeps an edited /etc/motiond/motiond.yaml across upgrades.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/packaging/debian/postinst
    ${PROJECT_SOURCE_DIR}/packaging/debian/postrm
    ${PROJECT_SOURCE_DIR}/packaging/debian/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
