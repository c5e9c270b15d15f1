# Writes OUTPUT from cmake/version.hpp.in with the working tree's `git describe` at build time
# (run by the capsflow_version_header target on every build; configure_file rewrites OUTPUT only
# when its text changes, so an unchanged version recompiles nothing). At configure time only, a
# commit made afterwards would have left every output file naming the configure-time commit.
# In: SOURCE_DIR, OUTPUT, PROJECT_VERSION.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE CAPSFLOW_GIT_SHA
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CAPSFLOW_GIT_SHA)
  set(CAPSFLOW_GIT_SHA "unknown")
endif()
configure_file(${SOURCE_DIR}/cmake/version.hpp.in ${OUTPUT} @ONLY)
