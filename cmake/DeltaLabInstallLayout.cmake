# Where an installed DeltaLab keeps its files (GNUInstallDirs), and the generated headers that
# tell the programs: <deltalab/version.h> (the one version, from project()) and
# <deltalab/install_dirs.h> (the data folders relative to the programs' folder, so an installed
# copy finds them under any prefix, and the checkout a build tree falls back to).
#
#   bin/                         deltalab, deltasim, deltactl
#   share/deltalab/examples/     example programs (.ls) and point lists (.csv)
#   share/deltalab/translations/ deltalab_<lang>.qm
#   share/doc/deltalab/          user guide (+ screenshots), register map, program language
#   share/man/man1/              one page per program
#   share/applications/, share/metainfo/, share/icons/hicolor/   desktop integration
#   lib/systemd/system/          deltasim.service (the lab server)
#   etc/deltalab/deltasim.json   its configuration (/etc when the prefix is /usr)

# Debian's name for the documentation folder, not GNUInstallDirs' share/doc/DeltaLab (a tree
# configured before this line has an empty entry: that is no choice of the user's).
if(NOT CMAKE_INSTALL_DOCDIR)
    set(CMAKE_INSTALL_DOCDIR "share/doc/deltalab" CACHE PATH "Documentation (DOCDIR)" FORCE)
endif()
include(GNUInstallDirs)

# The desktop id (reverse DNS): the .desktop file, the AppStream component and the icon's name.
set(DELTALAB_APP_ID "org.deltalab.DeltaLab")

set(DELTALAB_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/deltalab")
set(DELTALAB_INSTALL_EXAMPLESDIR "${DELTALAB_INSTALL_DATADIR}/examples")
set(DELTALAB_INSTALL_TRANSLATIONSDIR "${DELTALAB_INSTALL_DATADIR}/translations")
# systemd looks for units below /usr/lib, /lib and /usr/local/lib; relative, so that
# `cmake --install --prefix DIR` stays inside DIR.
set(DELTALAB_INSTALL_SYSTEMDUNITDIR "lib/systemd/system" CACHE PATH "systemd system units")

# Relative paths from the programs' folder, resolved at run time (relocatable installs).
file(RELATIVE_PATH DELTALAB_BIN_TO_EXAMPLES "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
    "${CMAKE_INSTALL_PREFIX}/${DELTALAB_INSTALL_EXAMPLESDIR}")
file(RELATIVE_PATH DELTALAB_BIN_TO_TRANSLATIONS "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
    "${CMAKE_INSTALL_PREFIX}/${DELTALAB_INSTALL_TRANSLATIONSDIR}")
file(RELATIVE_PATH DELTALAB_BIN_TO_DOC "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
    "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}")
# The build tree's own translations (the .qm files lrelease writes).
set(DELTALAB_BUILD_TRANSLATIONS_DIR "${PROJECT_BINARY_DIR}/translations")

set(DELTALAB_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")
configure_file(${PROJECT_SOURCE_DIR}/cmake/templates/version.h.in
    ${DELTALAB_GENERATED_INCLUDE_DIR}/deltalab/version.h @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/templates/install_dirs.h.in
    ${DELTALAB_GENERATED_INCLUDE_DIR}/deltalab/install_dirs.h @ONLY)

# The three programs link this for <deltalab/version.h>; the app for <deltalab/install_dirs.h>.
add_library(deltalab_version INTERFACE)
add_library(deltalab::version ALIAS deltalab_version)
target_include_directories(deltalab_version INTERFACE ${DELTALAB_GENERATED_INCLUDE_DIR})
