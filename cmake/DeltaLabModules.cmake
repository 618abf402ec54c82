# Layering the build enforces (docs/design.md §2.2 rule 1).
#
# Every module's headers live in include/deltalab/<module>/, but a target is given only the
# include roots of itself and of what it links: each module publishes a root of its own,
# build/include-roots/<module>/, holding one symbolic link deltalab/<module> to its folder.
# So `#include <deltalab/link/robot_link.h>` compiles in link, app and cli, and fails with
# "No such file or directory" in core or sim, which do not link deltalab::link.
# tests/layering checks that a wrong-way include fails to build.

# deltalab_public_headers(TARGET MODULE [HEADER...]): TARGET publishes include/deltalab/MODULE;
# the HEADERs named (file names in that folder) become its sources, so that AUTOMOC sees them.
function(deltalab_public_headers target module)
    foreach(header ${ARGN})
        target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include/deltalab/${module}/${header})
    endforeach()
    set(root ${PROJECT_BINARY_DIR}/include-roots/${module})
    if(NOT EXISTS ${root}/deltalab/${module})
        file(MAKE_DIRECTORY ${root}/deltalab)
        file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/deltalab/${module}
            ${root}/deltalab/${module} SYMBOLIC)
    endif()
    target_include_directories(${target} PUBLIC ${root})
endfunction()

# deltalab_check_sources_listed(DIR...): sources are listed by hand in each folder's
# CMakeLists.txt (one way of listing them; a new file shows in review). A .cpp under DIR that no
# target of DIR lists, or a header of include/deltalab/<module> with a Q_OBJECT that no target
# lists (AUTOMOC only sees listed headers), stops the configure step, instead of becoming code
# or tests that silently never build.
function(deltalab_check_sources_listed)
    foreach(dir ${ARGN})
        set(listed)
        get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
        foreach(target ${targets})
            get_target_property(sources ${target} SOURCES)
            if(NOT sources)
                continue()
            endif()
            foreach(source ${sources})
                if(source MATCHES "^\\$<")
                    continue()
                endif()
                get_filename_component(source ${source} ABSOLUTE BASE_DIR ${dir})
                list(APPEND listed ${source})
            endforeach()
        endforeach()
        file(GLOB_RECURSE present ${dir}/*.cpp)
        file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${dir})
        if(relative MATCHES "^src/([a-z_]+)$")
            file(GLOB headers ${PROJECT_SOURCE_DIR}/include/deltalab/${CMAKE_MATCH_1}/*.h)
            foreach(header ${headers})
                file(STRINGS ${header} qobject REGEX "^[ \t]*Q_OBJECT")
                if(qobject)
                    list(APPEND present ${header})
                endif()
            endforeach()
        endif()
        foreach(file ${present})
            if(NOT file IN_LIST listed)
                file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${file})
                message(FATAL_ERROR
                    "${name} is in no target: list it in ${relative}/CMakeLists.txt")
            endif()
        endforeach()
    endforeach()
endfunction()
