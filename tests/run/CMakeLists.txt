add_test(NAME run.ResumeAfterKillIsBitwiseIdentical
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill_test.sh $<TARGET_FILE:capsflow>)
set_tests_properties(run.ResumeAfterKillIsBitwiseIdentical PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME run.EnsembleIsJobIndependentAndResumable
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ensemble_test.sh $<TARGET_FILE:capsflow>)
set_tests_properties(run.EnsembleIsJobIndependentAndResumable PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME run.SweepReportsFailedPointsAndKeepsQuotedValues
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:capsflow>)
set_tests_properties(run.SweepReportsFailedPointsAndKeepsQuotedValues PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME run.ShippedConfigsAndSweepsValidate
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_configs_test.sh $<TARGET_FILE:capsflow> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(run.ShippedConfigsAndSweepsValidate PROPERTIES LABELS integration TIMEOUT 120)
capsflow_add_test(run_unit_tests LABEL unit
  SOURCES sweep_and_analysis_test.cpp ensemble_rank_share_test.cpp initial_state_test.cpp sphere_clearance_test.cpp
          run_folder_test.cpp observables_row_test.cpp divergence_guard_test.cpp capsule_stepper_test.cpp
          stability_monitor_test.cpp checkpointer_test.cpp progress_reporter_test.cpp run_summary_test.cpp
          rest_state_cache_test.cpp
  LIBS capsflow_run)
# The column table test reads docs/reference/output-formats.md.
target_compile_definitions(run_unit_tests PRIVATE CAPSFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
capsflow_add_test(run_integration_tests LABEL integration
  SOURCES time_step_stability_test.cpp
  LIBS capsflow_run)
if(CAPSFLOW_ENABLE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_test(NAME run.MpiRanksAreBitwiseEqualToOneProcess
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_ensemble_test.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:capsflow>)
  set_tests_properties(run.MpiRanksAreBitwiseEqualToOneProcess PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME run.MpiLadderIsTheSingleProcessLadder
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_converge_test.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:capsflow>)
  set_tests_properties(run.MpiLadderIsTheSingleProcessLadder PROPERTIES LABELS integration TIMEOUT 300)
endif()
add_test(NAME run.MirroredForcingGivesMirroredTrajectory
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mirror_trajectory_test.sh $<TARGET_FILE:capsflow>)
set_tests_properties(run.MirroredForcingGivesMirroredTrajectory PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME run.SignalStopsWithCheckpointAndResumesBitwise
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_on_signal_test.sh $<TARGET_FILE:capsflow>)
set_tests_properties(run.SignalStopsWithCheckpointAndResumesBitwise PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME run.ConvergeLadderIsConsistentAndResumable
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/converge_test.sh $<TARGET_FILE:capsflow> ${PROJECT_SOURCE_DIR})
set_tests_properties(run.ConvergeLadderIsConsistentAndResumable PROPERTIES LABELS integration TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_WAIT_POLICY=PASSIVE")
# Pinned physics (tests/data/README.md): fails when a physics default changes.
add_test(NAME run.PinnedPhysicsUnchanged
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pinned_physics_test.py $<TARGET_FILE:capsflow>)
set_tests_properties(run.PinnedPhysicsUnchanged PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OMP_NUM_THREADS=2;OMP_WAIT_POLICY=PASSIVE")
# The atlas driver (scripts/reproduce_atlas.py) on the smallest case.
add_test(NAME run.AtlasDriverScoresAndResumes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/atlas_smoke_test.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(run.AtlasDriverScoresAndResumes PROPERTIES LABELS integration TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/python;OMP_WAIT_POLICY=PASSIVE")
capsflow_isolate_cache()
