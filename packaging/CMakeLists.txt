# What `cmake --install` puts beside the three programs (the layout is in
# cmake/DeltaLabInstallLayout.cmake): the example programs and point lists, the docs, the
# desktop entry, AppStream metadata and icons of the pendant, the lab-server service with its
# configuration, and a man page per program. cmake/DeltaLabPackaging.cmake makes the Debian
# package of the same files.

# --- examples and docs: what Help → Examples and Help → User guide open ----------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/programs/
    DESTINATION ${DELTALAB_INSTALL_EXAMPLESDIR}
    FILES_MATCHING PATTERN "*.ls" PATTERN "*.csv")
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md ${PROJECT_SOURCE_DIR}/docs/register-map.md
    ${PROJECT_SOURCE_DIR}/docs/program-language.md
    DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/screenshots DESTINATION ${CMAKE_INSTALL_DOCDIR}
    FILES_MATCHING PATTERN "*.png")
# The release date as a Debian changelog wants it: "Wed, 16 Dec 2026 00:00:00 +0000".
string(REGEX MATCH "^([0-9][0-9][0-9][0-9])-0?([0-9]+)-0?([0-9]+)$" _date "${DELTALAB_RELEASE_DATE}")
if(NOT _date)
    message(FATAL_ERROR "DELTALAB_RELEASE_DATE must be YYYY-MM-DD, not ${DELTALAB_RELEASE_DATE}")
endif()
set(_year ${CMAKE_MATCH_1})
set(_month ${CMAKE_MATCH_2})
set(_day ${CMAKE_MATCH_3})
# Sakamoto's day of the week (0 = Sunday).
set(_offsets 0 3 2 5 0 3 5 1 4 6 2 4)
math(EXPR _m0 "${_month} - 1")
list(GET _offsets ${_m0} _offset)
set(_y ${_year})
if(_month LESS 3)
    math(EXPR _y "${_y} - 1")
endif()
math(EXPR _weekday "(${_y} + ${_y} / 4 - ${_y} / 100 + ${_y} / 400 + ${_offset} + ${_day}) % 7")
set(_weekdays Sun Mon Tue Wed Thu Fri Sat)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(GET _weekdays ${_weekday} _weekday_name)
list(GET _months ${_m0} _month_name)
set(DELTALAB_RELEASE_DATE_RFC2822 "${_weekday_name}, ${_day} ${_month_name} ${_year} 00:00:00 +0000")

# Debian's copyright file and changelog (compressed without a timestamp, as dpkg wants it).
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
    COMMAND gzip -9nf -k ${CMAKE_CURRENT_BINARY_DIR}/changelog
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog VERBATIM)
add_custom_target(deltalab_changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- desktop integration of the pendant ---------------------------------------------------
configure_file(deltalab.desktop.in ${CMAKE_CURRENT_BINARY_DIR}/${DELTALAB_APP_ID}.desktop @ONLY)
configure_file(deltalab.metainfo.xml.in
    ${CMAKE_CURRENT_BINARY_DIR}/${DELTALAB_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${DELTALAB_APP_ID}.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${DELTALAB_APP_ID}.metainfo.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/deltalab.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${DELTALAB_APP_ID}.svg)
foreach(size 16 22 24 32 48 64 128 256 512)
    install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/deltalab-${size}.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
        RENAME ${DELTALAB_APP_ID}.png)
endforeach()

# --- the lab server: deltasim.service and /etc/deltalab/deltasim.json -----------------------
# Written at install time for the prefix installed into (install_service.cmake), so that
# `cmake --install --prefix DIR` gets a unit that starts DIR's deltasim.
install(CODE "
set(DELTALAB_SERVICE_TEMPLATE \"${CMAKE_CURRENT_SOURCE_DIR}/deltasim.service.in\")
set(DELTALAB_SERVICE_CONFIG \"${CMAKE_CURRENT_SOURCE_DIR}/deltasim.json\")
set(DELTALAB_SERVICE_WORK_DIR \"${CMAKE_CURRENT_BINARY_DIR}/service\")
set(DELTALAB_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
set(DELTALAB_SYSTEMDUNITDIR \"${DELTALAB_INSTALL_SYSTEMDUNITDIR}\")
")
install(SCRIPT install_service.cmake)

# --- man pages, made from each program's --help and --version at build time ------------------
# help2man runs the programs, so a sanitizer or fuzzer build (whose programs print reports of
# their own) does not make them.
find_program(DELTALAB_HELP2MAN help2man)
if(DELTALAB_SANITIZE OR DELTALAB_FUZZ)
    set(DELTALAB_MAN_PAGES OFF)
elseif(NOT DELTALAB_HELP2MAN)
    message(WARNING "help2man not found: no man pages (scripts/deps.sh installs it)")
    set(DELTALAB_MAN_PAGES OFF)
else()
    set(DELTALAB_MAN_PAGES ON)
endif()
set(DELTALAB_MAN_PAGES ${DELTALAB_MAN_PAGES} PARENT_SCOPE) # tests/install checks them
if(DELTALAB_MAN_PAGES)
    set(_man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
    # The pages name the files of the configured prefix (/usr and /etc in the package).
    set(DELTALAB_FULL_EXAMPLESDIR ${CMAKE_INSTALL_PREFIX}/${DELTALAB_INSTALL_EXAMPLESDIR})
    set(DELTALAB_FULL_TRANSLATIONSDIR ${CMAKE_INSTALL_PREFIX}/${DELTALAB_INSTALL_TRANSLATIONSDIR})
    set(DELTALAB_FULL_DOCDIR ${CMAKE_INSTALL_FULL_DOCDIR})
    set(DELTALAB_FULL_SYSCONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR})
    set(_pages)
    foreach(program deltalab deltasim deltactl)
        if(NOT TARGET ${program})
            continue()
        endif()
        configure_file(man/${program}.h2m.in ${_man_dir}/${program}.h2m @ONLY)
        add_custom_command(OUTPUT ${_man_dir}/${program}.1.gz
            COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${DELTALAB_HELP2MAN}
                -DPROGRAM=$<TARGET_FILE:${program}>
                -DINCLUDE=${_man_dir}/${program}.h2m
                -DOUTPUT=${_man_dir}/${program}.1
                -P ${CMAKE_CURRENT_SOURCE_DIR}/make_man_page.cmake
            DEPENDS ${program} ${_man_dir}/${program}.h2m
                ${CMAKE_CURRENT_SOURCE_DIR}/make_man_page.cmake
            COMMENT "Man page of ${program} (help2man)" VERBATIM)
        list(APPEND _pages ${_man_dir}/${program}.1.gz)
    endforeach()
    add_custom_target(deltalab_man_pages ALL DEPENDS ${_pages})
    install(FILES ${_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
