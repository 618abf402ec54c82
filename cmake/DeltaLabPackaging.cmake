# The Debian package: `cpack -G DEB` in a build tree configured for the prefix /usr makes
# deltalab_<version>_amd64.deb of everything `cmake --install` installs. scripts/package.sh does
# it all from a clean tree (Release, Debian's hardening flags, lintian).
set(CPACK_PACKAGE_NAME "deltalab")
set(CPACK_PACKAGE_VENDOR "DeltaLab maintainers")
set(CPACK_PACKAGE_CONTACT "${DELTALAB_MAINTAINER}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "teaching pendant for a delta robot, with a virtual robot")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES "/build.*/" "/\\\\.git/")

set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT") # deltalab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${DELTALAB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "education")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# The libraries the programs link, from dpkg-shlibdeps; plus what Qt loads at run time.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, init-system-helpers (>= 1.52)")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xdg-utils")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qt6-translations-l10n, qt6-wayland")
# The long description; CPack puts the summary above it as the synopsis and indents it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "DeltaLab is a teaching pendant for a delta (parallel) robot, made for
robotics courses. Students jog the robot in joint mode (three motor angles)
and in world mode (x, y, z), teach and replay points, and write small
TP-style robot programs; instructors set the robot's dimensions.

The pendant (deltalab) talks Modbus TCP to any robot that speaks its register
map and embeds its own virtual robot, so it works on a fresh machine. The
package also has the virtual robot as a lab server (deltasim, with a systemd
service for a class's robots) and a command-line tool (deltactl) for
kinematics, moves, replays and program checks.")
# The lab server's configuration is the administrator's: dpkg keeps their edits. The
# maintainer scripts only tell systemd about the unit and stop a running server on removal.
file(WRITE ${PROJECT_BINARY_DIR}/packaging/conffiles "/etc/deltalab/deltasim.json\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${PROJECT_BINARY_DIR}/packaging/conffiles"
    "${PROJECT_SOURCE_DIR}/packaging/debian/postinst" "${PROJECT_SOURCE_DIR}/packaging/debian/prerm"
    "${PROJECT_SOURCE_DIR}/packaging/debian/postrm")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
