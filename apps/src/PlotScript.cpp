#include "PlotScript.hpp"

#include <cstdlib>
#include <iostream>

#include "AtomicFile.hpp"

namespace landslide::app {

bool runPlotScript(const std::filesystem::path& dir, const std::string& script_name, const char* script,
                   const std::filesystem::path& picture) {
  const auto path = dir / script_name;
  writeFileAtomically(path, script);
  const std::string cmd = "/usr/bin/python3 '" + path.string() + "' '" + dir.string() + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "warning: could not make " << picture.string()
              << " (needs /usr/bin/python3 with matplotlib: apt-get install python3-matplotlib)\n";
    return false;
  }
  return true;
}

}  // namespace landslide::app
