// Prints a sweep database's episode rows without the measured times, one line per row, sorted:
// two databases of the same suite print the same lines exactly when they hold the same episodes.
// Used by the cluster test to compare a Slurm-sharded sweep with an unsharded one.
//
// Usage: occnav_db_rows DB
#include <cstdio>
#include <exception>

#include "../unit/sweep/sweep_test_util.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: occnav_db_rows DB\n");
    return 2;
  }
  try {
    for (const std::string& row : occnav::test::comparable_rows(argv[1])) std::printf("%s\n", row.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "occnav_db_rows: %s: %s\n", argv[1], e.what());
    return 2;
  }
  return 0;
}
