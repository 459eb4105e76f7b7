# The git commit this build was configured from, for the manifests' tool version.
set(VALVESPH_GIT_COMMIT "unknown")
set(VALVESPH_GIT_SHORT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE _c OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _r)
  if(_r EQUAL 0)
    set(VALVESPH_GIT_COMMIT ${_c})
    string(SUBSTRING ${_c} 0 10 VALVESPH_GIT_SHORT)
  endif()
  # Re-configure when HEAD moves so the version follows the commit.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/.git/HEAD)
  if(EXISTS ${CMAKE_SOURCE_DIR}/.git/refs/heads/main)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 ${CMAKE_SOURCE_DIR}/.git/refs/heads/main)
  endif()
endif()
