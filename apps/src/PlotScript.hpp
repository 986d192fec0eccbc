#pragma once
// The pictures of a run (Figure 2 of a strength search, Figure 6 of a landslide, a calibration) are
// matplotlib scripts written beside their data, so a user can rerun and restyle them.
#include <filesystem>
#include <string>

namespace landslide::app {

// Writes `script` as DIR/`script_name` and runs it with /usr/bin/python3 on DIR. When it cannot run,
// warns that `picture` was not made and returns false; the run goes on either way.
bool runPlotScript(const std::filesystem::path& dir, const std::string& script_name, const char* script,
                   const std::filesystem::path& picture);

}  // namespace landslide::app
