// Internal helpers shared by the Landslide filters: reading the particle arrays and run metadata
// that `landslide run` writes, and the ground surface of a particle cloud. Not part of the module API.
#ifndef LandslideParticleCloud_h
#define LandslideParticleCloud_h

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "landslide/coupling/ParticleCloud.hpp"

class vtkDataSet;
class vtkFieldData;
class vtkTable;

namespace landslide_filters {

// The cloud and its height field are core's (landslide::coupling), shared with the SPH->DEM transition.
using ParticleCloud = landslide::coupling::ParticleCloud;
using HeightField = landslide::coupling::HeightField;

// Reads points, and mass/density when present (volume = 1 otherwise). Returns false if empty.
bool ReadCloud(vtkDataSet* input, ParticleCloud& cloud);

// A scalar point array by name (empty if absent or not 1-component).
std::vector<double> ReadScalar(vtkDataSet* input, const std::string& name);
// A 3-component point array by name (empty if absent).
std::vector<double> ReadVector(vtkDataSet* input, const std::string& name);

// A number from the field data that `landslide run` writes (e.g. "spacing_m"), or `fallback`.
double FieldNumber(vtkDataSet* input, const char* name, double fallback);

// Typical particle spacing: the field data's spacing_m, else sqrt(mean volume) (2D) or cbrt (3D).
double EstimateSpacing(vtkDataSet* input, const ParticleCloud& cloud);

// The ground surface of the cloud (landslide::coupling::groundSurface).
inline HeightField GroundSurface(const ParticleCloud& cloud, double bin, double spacing) {
  return landslide::coupling::groundSurface(cloud, bin, spacing);
}

// Writes a named one-value array into field data (replacing one of the same name).
void SetFieldNumber(vtkFieldData* fd, const char* name, double value);

// A one-row table of named numbers, each also as field data (what "Plot Data Over Time" and scripts read).
void SetOneRow(vtkTable* table, std::initializer_list<std::pair<const char*, double>> row);

}  // namespace landslide_filters

#endif
