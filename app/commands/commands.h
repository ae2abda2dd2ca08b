// commands.h: each subcommand registers its options and its action with CLI11.
#ifndef LINESPACE_APP_COMMANDS_H
#define LINESPACE_APP_COMMANDS_H

#include <CLI/CLI.hpp>

namespace ls {

void add_render_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_accuracy_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_dump_command(CLI::App& app);
void add_devices_command(CLI::App& app);
void add_stress_command(CLI::App& app);
void add_explain_command(CLI::App& app);
void add_play_command(CLI::App& app);
void add_view_command(CLI::App& app);

// compare, accuracy, report, stress, explain and view for a build that leaves
// them out (the GPU bundle): each refuses with one line.
void add_left_out_commands(CLI::App& app);

}  // namespace ls

#endif
