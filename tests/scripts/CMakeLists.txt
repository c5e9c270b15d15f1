# The analysis scripts in scripts/ (and the study scripts beside the notes in docs/notes/) that
# carry numbers into docs/, and the documentation check, tested with Debian's python3.
# Own --basetemp: parallel pytest sessions otherwise prune each other's (tests/python/CMakeLists.txt).
add_test(NAME scripts.pytest COMMAND /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
         --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_pytest)
set_tests_properties(scripts.pytest PROPERTIES LABELS unit)
capsflow_isolate_cache()
