# The analysis scripts in scripts/ that carry numbers into docs/, tested with Debian's python3.
add_test(NAME scripts.pytest COMMAND /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider)
set_tests_properties(scripts.pytest PROPERTIES LABELS unit)
