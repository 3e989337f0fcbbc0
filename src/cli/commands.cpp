#include "commands.hpp"

namespace occnav::cli {

// Declared here, defined in cmd_<name>.cpp. Add a line to each list when adding a command.
Command make_run_command();
Command make_validate_command();
Command make_planners_command();
Command make_compare_command();
Command make_sweep_command();
Command make_merge_command();
Command make_table_command();
Command make_check_command();
Command make_reproduce_command();
Command make_generate_command();
Command make_render_command();
Command make_benchmark_command();
Command make_report_command();
Command make_import_command();

std::vector<Command> all_commands() {
  return {make_run_command(), make_validate_command(), make_planners_command(), make_compare_command(),
          make_sweep_command(), make_merge_command(), make_table_command(), make_check_command(),
          make_reproduce_command(), make_generate_command(), make_render_command(), make_benchmark_command(),
          make_report_command(), make_import_command()};
}

}  // namespace occnav::cli
