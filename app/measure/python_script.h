// python_script.h: run one of the project's Python scripts (matplotlib
// figures: validation/plot_accuracy.py, app/explain/explain_figures.py).
#ifndef LINESPACE_APP_PYTHON_SCRIPT_H
#define LINESPACE_APP_PYTHON_SCRIPT_H

#include <string>
#include <vector>

namespace ls {

// Run the script at `path` (relative to the source tree) with `arguments`
// through Debian's /usr/bin/python3 (whose python3-matplotlib another python3
// earlier on PATH may not see; python3 from PATH where it is missing).
// Returns the exit status (0: success).
int run_python_script(const std::string& path, const std::vector<std::string>& arguments);

}  // namespace ls

#endif
