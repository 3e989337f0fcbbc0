// The git commit (12 hex digits, or "unknown" outside a git checkout) of the sources this binary
// was built from, refreshed on every build by cmake/write_git_commit.cmake.
#pragma once

namespace occnav {

const char* build_git_commit();

}  // namespace occnav
