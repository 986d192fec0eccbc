#pragma once
// Particle snapshots as VTK XML unstructured grids (appended raw binary, zlib) and the ParaView
// collection (.pvd) that makes them a time series. VTK has no PVD writer, so the small collection
// file is written here.
#include <vtkDoubleArray.h>
#include <vtkNew.h>

#include <filesystem>
#include <string>
#include <vector>

#include "landslide/sph/ParticleSet.hpp"

class vtkDataObject;
class vtkUnstructuredGrid;
class vtkXMLWriter;

namespace landslide::app {

enum class ParticleSelection { Soil, Boundary };

// How the (zlib-compressed) arrays are stored. Appended raw binary is smallest, but the VTK 9.2 reader
// of Debian 12's ParaView 5.11 cannot read appended data at all (raw or base64) since its expat
// (2.5.0-1+deb12u5) carries "reparse deferral": VTK issue 19258, "not well-formed (invalid token)".
// Inline base64 is plain XML and reads everywhere.
enum class VtuEncoding { InlineBase64, AppendedRaw };

// Run metadata written as field data, so filters and ParaView's spreadsheet see it.
struct SnapshotInfo {
  double time_s = 0.0;
  double smoothing_length_m = 0.0;
  double spacing_m = 0.0;
  int dimension = 2;
};

// Writes the selected particles of `p` with all their fields to `path` (atomically).
void writeParticlesVtu(const ParticleSet& p, ParticleSelection which, const std::filesystem::path& path,
                       const SnapshotInfo& info, VtuEncoding encoding = VtuEncoding::InlineBase64);

// A named double array of `n` tuples with `components` components, values unset (SPH and DEM snapshots).
vtkNew<vtkDoubleArray> makeArray(const char* name, int components, vtkIdType n);

// Writes any unstructured grid as a VTU file (atomically), with the given array storage.
void writeGridFile(vtkUnstructuredGrid* grid, const std::filesystem::path& path, VtuEncoding encoding);
// Any VTK XML writer (polydata, image data, ...) on `data`, zlib-compressed, through memory and then
// atomically to `path`: what every VTK XML file of a run is written with.
void writeXmlFile(vtkXMLWriter* writer, vtkDataObject* data, const std::filesystem::path& path,
                  VtuEncoding encoding = VtuEncoding::InlineBase64);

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
