# The CI regression gate (issue 5): run the quick suite, then `occnav check` it against
# baselines/quick.json; a change that makes a planner worse fails this test. Active once the
# baseline exists (write it with: occnav check DB --baseline baselines/quick.json --update).
set(OCCNAV_GATE_BASELINE ${CMAKE_SOURCE_DIR}/baselines/quick.json)
set(OCCNAV_GATE_DIR ${CMAKE_BINARY_DIR}/regression-gate)
if(EXISTS ${OCCNAV_GATE_BASELINE} AND TARGET occnav)
  add_test(NAME regression_gate_sweep
           COMMAND ${CMAKE_COMMAND} -E rm -rf ${OCCNAV_GATE_DIR})
  add_test(NAME regression_gate_run
           COMMAND $<TARGET_FILE:occnav> sweep ${CMAKE_SOURCE_DIR}/scenarios/suites/quick.yaml
                   --out ${OCCNAV_GATE_DIR} --jobs 2 --quiet)
  add_test(NAME regression_gate_check
           COMMAND $<TARGET_FILE:occnav> check ${OCCNAV_GATE_DIR}/quick.db --baseline ${OCCNAV_GATE_BASELINE}
                   --junit ${OCCNAV_GATE_DIR}/junit.xml)
  set_tests_properties(regression_gate_sweep PROPERTIES FIXTURES_SETUP gate_clean LABELS gate)
  set_tests_properties(regression_gate_run PROPERTIES FIXTURES_REQUIRED gate_clean FIXTURES_SETUP gate_db
                       LABELS gate TIMEOUT 600)
  set_tests_properties(regression_gate_check PROPERTIES FIXTURES_REQUIRED gate_db LABELS gate)
endif()
