// The stress-strain plot (docs/design.md "Output files": <test>/curve.png), drawn by scripts/plot_curve.py
// with Debian's /usr/bin/python3 and matplotlib. A plot is optional: failures come back as a message
// for the caller to print, never as an exception.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace cdem {

// The interpreter that owns Debian's python3-matplotlib (a python3 earlier on PATH may lack it).
inline constexpr const char* plot_python = "/usr/bin/python3";

// The folder of the plot scripts: override_dir when not empty (the environment variable
// CDEM_SCRIPTS_DIR); else <folder of exe_path>/relative when it holds plot_curve.py (an installed
// program: bin/../share/cdem/scripts); else source_dir when it does (a program in its build tree);
// else the installed folder, for the "missing" message to name.
std::string find_scripts_dir(const std::string& override_dir, const std::string& exe_path, const std::string& relative,
                             const std::string& source_dir);
// plot_curve.py in the folder find_scripts_dir gives for this program.
std::string plot_curve_script();

// Runs `plot_python script png csv1 label1 csv2 label2 ...` without a shell (arguments reach the
// script verbatim). Returns true when the script succeeded and `png` exists; otherwise false, with
// `message` saying why, e.g. "out/compression/curve.png not written: /usr/bin/python3 with matplotlib
// is missing (apt-get install python3-matplotlib)" or the script's own one-line error. An empty
// label lets the script name the curve after its folder.
// Runs `plot_python script arguments...`, which must write `png`; false with `message` otherwise.
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments, const std::string& png,
                     std::string& message);

// `options` go before png (--overlay, --title TEXT: see the script).
bool plot_curves(const std::string& script, const std::string& png,
                 const std::vector<std::pair<std::string, std::string>>& csv_and_labels, std::string& message,
                 const std::vector<std::string>& options = {});

}  // namespace cdem
