# The small robustness suite (scenarios/suites/robustness-quick.yaml: eight short scenes of the
# robust family, cmpc and the tracker) runs end to end, and its robustness table counts every
# episode. The full suite (robustness.yaml) is a command, not a test (README, Robustness).
set(OCCNAV_ROBUST_DIR ${CMAKE_BINARY_DIR}/robustness-quick)
if(TARGET occnav)
  add_test(NAME robustness_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${OCCNAV_ROBUST_DIR})
  add_test(NAME robustness_quick_sweep
           COMMAND $<TARGET_FILE:occnav> sweep ${CMAKE_SOURCE_DIR}/scenarios/suites/robustness-quick.yaml
                   --out ${OCCNAV_ROBUST_DIR} --jobs 2 --quiet)
  add_test(NAME robustness_quick_table
           COMMAND $<TARGET_FILE:occnav> table ${OCCNAV_ROBUST_DIR}/robustness-quick.db --layout robustness --format csv)
  set_tests_properties(robustness_quick_clean PROPERTIES FIXTURES_SETUP robust_clean LABELS robustness)
  set_tests_properties(robustness_quick_sweep PROPERTIES FIXTURES_REQUIRED robust_clean FIXTURES_SETUP robust_db
                       LABELS robustness TIMEOUT 900)
  # Both planners with all 8 episodes finished (episodes column 8, failed column 0).
  set_tests_properties(robustness_quick_table PROPERTIES FIXTURES_REQUIRED robust_db LABELS robustness
                       PASS_REGULAR_EXPRESSION "\ncmpc,,8,0,[^\n]*\ntracker,,8,0,")
endif()
