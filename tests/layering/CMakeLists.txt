# The build enforces the layering (cmake/DeltaLabModules.cmake): a target sees the headers of
# the modules it links and no others. Each case is an object library outside `all` that ctest
# builds, including one header as code of one module. A right-way case must build, so that a
# wrong-way case fails because of its include and not because of the setup; a wrong-way case
# passes only when the compiler reports the header as not found.
if(NOT (TARGET deltalab::core AND TARGET deltalab::sim_model AND TARGET deltalab::link))
    return()
endif()

function(layering_case name module header)
    add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL include_one.cpp)
    target_compile_definitions(layering_${name} PRIVATE DELTALAB_LAYERING_HEADER="${header}")
    target_link_libraries(layering_${name} PRIVATE deltalab::${module})
    add_test(NAME Layering.${name}
        COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_${name})
    # One build at a time in this tree.
    set_tests_properties(Layering.${name} PROPERTIES RESOURCE_LOCK deltalab_build_tree
        LABELS layering TIMEOUT 300)
endfunction()

function(layering_refused name module header)
    layering_case(${name} ${module} ${header})
    set_tests_properties(Layering.${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "${header}: No such file or directory")
endfunction()

layering_case(CoreSeesCore core deltalab/core/delta_kinematics.h)
layering_refused(CoreDoesNotSeeLink core deltalab/link/robot_link.h)
layering_refused(CoreDoesNotSeeSim core deltalab/sim/robot_model.h)
layering_case(SimSeesCore sim_model deltalab/core/register_map.h)
layering_refused(SimDoesNotSeeLink sim_model deltalab/link/robot_link.h)
layering_case(LinkSeesCore link deltalab/core/register_map.h)
layering_refused(LinkDoesNotSeeApp link deltalab/app/robot_session.h)
layering_refused(LinkDoesNotSeeSim link deltalab/sim/virtual_robot_server.h)
