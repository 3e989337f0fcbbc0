# A real distributed run: a single-node Slurm cluster (Debian's slurm-wlm and munge, configured in
# a temporary folder, loopback only) runs scripts/slurm-sweep.sh over 3 shards of the quick suite;
# the merged database must equal the unsharded sweep. Skipped (not failed) where Slurm or munge is
# not installed. Label: cluster.
if(TARGET occnav AND TARGET occnav_sweep)
  add_executable(occnav_db_rows ${CMAKE_CURRENT_SOURCE_DIR}/cluster/db_rows.cpp)
  target_link_libraries(occnav_db_rows PRIVATE occnav_sweep occnav_warnings)
  add_test(NAME cluster_slurm_sweep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_sweep_test.sh $<TARGET_FILE:occnav>
                   $<TARGET_FILE:occnav_db_rows> ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/scenarios/suites/quick.yaml 3)
  set_tests_properties(cluster_slurm_sweep PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
