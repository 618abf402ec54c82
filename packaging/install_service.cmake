# Run by `cmake --install` (packaging/CMakeLists.txt sets the DELTALAB_* variables first):
# writes deltasim.service for the prefix being installed into and puts the default lab
# configuration in that prefix's configuration folder, placed as GNUInstallDirs places
# SYSCONFDIR: prefix /usr or / → /etc, /opt/NAME → /etc/opt/NAME, any other → PREFIX/etc.
# The configuration is never overwritten: an instructor's edits survive a reinstall.

set(_prefix "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/+$" "" _prefix "${_prefix}")
if(_prefix STREQUAL "" OR _prefix STREQUAL "/usr")
    set(_sysconf "/etc")
elseif(_prefix MATCHES "^/opt/")
    set(_sysconf "/etc${_prefix}")
else()
    set(_sysconf "${_prefix}/etc")
endif()

set(DELTALAB_FULL_BINDIR "${_prefix}/${DELTALAB_BINDIR}")
set(DELTALAB_SYSCONF_FILE "${_sysconf}/deltalab/deltasim.json")
configure_file("${DELTALAB_SERVICE_TEMPLATE}" "${DELTALAB_SERVICE_WORK_DIR}/deltasim.service" @ONLY)
file(INSTALL "${DELTALAB_SERVICE_WORK_DIR}/deltasim.service"
    DESTINATION "${_prefix}/${DELTALAB_SYSTEMDUNITDIR}")

if(EXISTS "$ENV{DESTDIR}${DELTALAB_SYSCONF_FILE}")
    message(STATUS "Keeping: $ENV{DESTDIR}${DELTALAB_SYSCONF_FILE}")
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES "${DELTALAB_SYSCONF_FILE}")
else()
    file(INSTALL "${DELTALAB_SERVICE_CONFIG}" DESTINATION "${_sysconf}/deltalab")
endif()
