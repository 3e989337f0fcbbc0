# The small dense suite (scenarios/suites/dense-quick.yaml: two scenes of the dense family, cmpc
# and the tracker) runs end to end, and its robustness table counts every episode; the blind
# tracker is hit by a mover in both scenes. The full suite (dense.yaml) is a command, not a test.
set(OCCNAV_DENSE_DIR ${CMAKE_BINARY_DIR}/dense-quick)
if(TARGET occnav)
  add_test(NAME dense_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${OCCNAV_DENSE_DIR})
  add_test(NAME dense_quick_sweep
           COMMAND $<TARGET_FILE:occnav> sweep ${CMAKE_SOURCE_DIR}/scenarios/suites/dense-quick.yaml
                   --out ${OCCNAV_DENSE_DIR} --jobs 2 --quiet)
  add_test(NAME dense_quick_table
           COMMAND $<TARGET_FILE:occnav> table ${OCCNAV_DENSE_DIR}/dense-quick.db --layout robustness --format csv)
  set_tests_properties(dense_quick_clean PROPERTIES FIXTURES_SETUP dense_clean LABELS robustness)
  set_tests_properties(dense_quick_sweep PROPERTIES FIXTURES_REQUIRED dense_clean FIXTURES_SETUP dense_db
                       LABELS robustness TIMEOUT 600)
  # Both planners with both episodes finished (episodes 2, failed 0); the tracker safe in none, hit
  # by a mover in both (columns safe, reference_scenes, reference_safe, collision_mover).
  set_tests_properties(dense_quick_table PROPERTIES FIXTURES_REQUIRED dense_db LABELS robustness
                       PASS_REGULAR_EXPRESSION "\ncmpc,,2,0,[^\n]*\ntracker,,2,0,0,0,0,2,")
endif()
