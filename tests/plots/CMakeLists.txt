# The Python figures (python/capsflow_plots) on synthetic output folders; Debian's python3 has
# numpy, scipy, matplotlib, h5py and pytest.
add_test(NAME plots.pytest COMMAND /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
         --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_pytest)  # own basetemp: see tests/python/CMakeLists.txt
set_tests_properties(plots.pytest PROPERTIES LABELS integration
                     ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;MPLBACKEND=Agg")
