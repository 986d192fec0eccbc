#pragma once
// Particle snapshots as VTK XML unstructured grids (appended raw binary, zlib) and the ParaView
// collection (.pvd) that makes them a time series. VTK has no PVD writer, so the small collection
// file is written here.
#include <filesystem>
#include <string>
#include <vector>

#include "landslide/ParticleSet.hpp"

namespace landslide::app {

enum class ParticleSelection { Soil, Boundary };

// Writes the selected particles of `p` with all their fields to `path` (atomically).
void writeParticlesVtu(const ParticleSet& p, ParticleSelection which, const std::filesystem::path& path);

class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}
  // Adds a dataset (path relative to the .pvd) and rewrites the collection file.
  void add(double time, const std::string& relative_file);

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace landslide::app
