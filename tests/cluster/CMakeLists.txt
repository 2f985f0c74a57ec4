# dqanim on real schedulers. tools/slurm/render-array.sh on a one-node Slurm cluster that the test
# starts on loopback (munged, slurmctld and slurmd in the foreground, a generated slurm.conf; all
# stopped at the end): the array and its verify job, a cancelled task resubmitted with --resume,
# each compared byte for byte with a single-process render. Skipped (77) with the reason where
# the daemons cannot start (Slurm not installed, not root); tests/allowed-skips.txt lists that.
# The Dask half is a Python package test (tests/python/test_distributed.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cluster.slurm_array
         COMMAND Python3::Interpreter -B ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.py
                 $<TARGET_FILE:dqanim> ${PROJECT_SOURCE_DIR}/tools/slurm/render-array.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/helix_48.json)
# RUN_SERIAL: the test's node has the machine's two cores; other GL tests beside it would only
# slow both.
set_tests_properties(cluster.slurm_array PROPERTIES
  LABELS "cluster;gl" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL ON)
