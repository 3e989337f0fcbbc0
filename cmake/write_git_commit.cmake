# Writes OUT, a C++ source defining occnav::build_git_commit(), from `git rev-parse` in SRC. Run
# on every build (target occnav_git_commit); the file is rewritten only when the commit changed,
# so an unchanged commit rebuilds nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
endif()
set(text "// Generated at build time by cmake/write_git_commit.cmake; do not edit.\n#include \"occnav/core/build_commit.hpp\"\n\nconst char* occnav::build_git_commit() { return \"${commit}\"; }\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
