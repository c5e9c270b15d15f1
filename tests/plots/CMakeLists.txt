# The Python figures (python/capsflow_plots) on synthetic output folders; Debian's python3 has
# numpy, scipy, matplotlib, h5py and pytest. capsflow_plots computes its fits and statistics with
# the capsflow module, so the build's python/ comes first on PYTHONPATH (the source python/ holds
# capsflow_plots, and a capsflow/ without the compiled extension that must not shadow the built
# one); without the module there is nothing to test.
if(NOT CAPSFLOW_BUILD_PYTHON)
  return()
endif()
add_test(NAME plots.pytest COMMAND /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
         --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_pytest)  # own basetemp: see tests/python/CMakeLists.txt
set_tests_properties(plots.pytest PROPERTIES LABELS integration
                     ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/python;MPLBACKEND=Agg")
capsflow_isolate_cache()
