# Writes fleet/Version.h: the project version and the commit of the source tree it is built from.
# Included at configure time, and run as a script (cmake -P) at every build so that the commit recorded in
# benchmark logs follows commits and edits without re-running CMake. configure_file rewrites the header only
# when its text changes, so an unchanged tree recompiles nothing.
#   FLEET_VERSION        project version (e.g. 0.1.0)
#   FLEET_SOURCE_DIR     the source tree
#   FLEET_VERSION_HEADER the header to write
#   FLEET_COMMIT_OVERRIDE (optional) commit text for builds from a source archive
#   FLEET_VERSION_TEMPLATE cmake/Version.h.in
if(FLEET_COMMIT_OVERRIDE)
    set(FLEET_COMMIT ${FLEET_COMMIT_OVERRIDE})
    set(FLEET_COMMIT_KNOWN 1)
else()
    find_package(Git QUIET)
    set(rc 1)
    if(GIT_EXECUTABLE)
        execute_process(COMMAND ${GIT_EXECUTABLE} -C ${FLEET_SOURCE_DIR} describe --always --dirty
            RESULT_VARIABLE rc OUTPUT_VARIABLE FLEET_COMMIT ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    endif()
    if(rc EQUAL 0 AND FLEET_COMMIT MATCHES "^[0-9A-Za-z.-]+$")
        set(FLEET_COMMIT_KNOWN 1)
    else()
        set(FLEET_COMMIT nogit)
        set(FLEET_COMMIT_KNOWN 0)
    endif()
endif()
configure_file(${FLEET_VERSION_TEMPLATE} ${FLEET_VERSION_HEADER} @ONLY)
