// main.cpp: the linespace command line.
//
// Subcommands: render (trace one frame), compare (two id maps), accuracy and
// report (error against run time), bench (timings as JSON), dump (buffers),
// devices (OpenCL devices), stress (hard cases), explain (a walkthrough), play
// (a camera path without a window), view (the interactive window). The GPU
// bundle (LINESPACE_BUNDLE, gpu/bundle/) has render, bench, dump, devices and
// play, and refuses the others in one line. Every user error
// is an ls::Error, caught here: one line on stderr and exit status 1.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands/commands.h"
#include "common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"linespace: ray tracing with the Line Space (voxel grid + direction-based shafts)"};
  app.require_subcommand(1);
  ls::add_render_command(app);
  ls::add_bench_command(app);
  ls::add_dump_command(app);
  ls::add_devices_command(app);
  ls::add_play_command(app);
#ifdef LINESPACE_BUNDLE
  // The GPU bundle (gpu/bundle/): no Embree, OpenImageIO or window.
  ls::add_left_out_commands(app);
#else
  ls::add_compare_command(app);
  ls::add_accuracy_command(app);
  ls::add_report_command(app);
  ls::add_stress_command(app);
  ls::add_explain_command(app);
  ls::add_view_command(app);
#endif
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A bad command line (unknown option, missing or malformed value) is bad
    // input like any other: one line, exit status 1.
    std::fprintf(stderr, "linespace: %s (see --help)\n", e.what());
    return 1;
  } catch (const ls::Error& e) {
    std::fprintf(stderr, "linespace: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "linespace: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "linespace: %s\n", e.what());
    return 1;
  }
}
