# Reliability tests (issue 8) that drive the built binary from test_sweep (the SIGKILL test) need
# it built first, like test_cli.
if(TARGET test_sweep AND TARGET occnav)
  add_dependencies(test_sweep occnav)
endif()
