#include "Commands.hpp"

namespace landslide::app {
std::string versionString() { return LANDSLIDE_VERSION; }
}  // namespace landslide::app
