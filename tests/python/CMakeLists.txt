# pytest suite of the Python module, run with Debian's interpreter against the build tree.
set(CAPSFLOW_PYTEST_FILES
  test_arrays.py
  test_operators.py
  test_run.py
  test_analysis.py
  test_near_field_options_study.py
  test_rigid_torque_split.py
  test_rest_state.py
  test_slow_variables.py
  test_pitch_stiffness.py
  test_prolongation.py
  test_snapshot_readers.py)
# Each file gets its own --basetemp: pytest's default /tmp/pytest-of-USER/pytest-N keeps only the
# 3 newest N, so sessions that ctest -j runs side by side delete each other's temporary folders.
foreach(file IN LISTS CAPSFLOW_PYTEST_FILES)
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_${stem}
            ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${stem} PROPERTIES
    LABELS integration
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CAPSFLOW_CLI=$<TARGET_FILE:capsflow>;OMP_NUM_THREADS=2")
endforeach()
capsflow_isolate_cache()
