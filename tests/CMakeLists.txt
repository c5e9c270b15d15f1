# Runs start settled by default (run.start): their rest states go to a cache in the build tree,
# never into the user's home (run/rest_state_cache.hpp).
set(CAPSFLOW_TEST_CACHE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rest-state-cache)
# Gives every test added so far in the calling directory that cache.
function(capsflow_isolate_cache)
  get_directory_property(names TESTS)
  foreach(name IN LISTS names)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT CAPSFLOW_CACHE_DIR=${CAPSFLOW_TEST_CACHE_DIR})
  endforeach()
endfunction()

# capsflow_add_test(NAME LABEL <unit|integration|verification> SOURCES ... LIBS ...)
# One GoogleTest executable per call; each test case becomes a CTest test with the label.
function(capsflow_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} capsflow_options GTest::gtest GTest::gtest_main)
  # Passive OpenMP waits: spinning threads on a loaded machine slow a test 40-70x.
  # (One variable per property: gtest_discover_tests splits a list value.)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       ENVIRONMENT_MODIFICATION CAPSFLOW_CACHE_DIR=set:${CAPSFLOW_TEST_CACHE_DIR}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The README's test command also checks the layout of every C++ source (.clang-format).
add_test(NAME format.ClangFormatClean COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format.ClangFormatClean PROPERTIES LABELS unit)
# Docs, examples, scripts and sources name no development history and no path outside the clone.
add_test(NAME docs.NoHistoryOrOutsidePaths COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-no-history.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.NoHistoryOrOutsidePaths PROPERTIES LABELS unit)

add_subdirectory(mesh)
add_subdirectory(stokes)
add_subdirectory(membrane)
add_subdirectory(forcing)
add_subdirectory(time)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(run)
add_subdirectory(analysis)
add_subdirectory(theory)
add_subdirectory(plots)
add_subdirectory(scripts)
add_subdirectory(gpu)  # CPU-side tests always; device tests only with CAPSFLOW_ENABLE_CUDA
if(CAPSFLOW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
