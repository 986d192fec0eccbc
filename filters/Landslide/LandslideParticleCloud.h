// Internal helpers shared by the Landslide filters: reading the particle arrays and run metadata
// that `landslide run` writes, and the ground surface of a particle cloud. Not part of the module API.
#ifndef LandslideParticleCloud_h
#define LandslideParticleCloud_h

#include <string>
#include <vector>

class vtkDataSet;
class vtkFieldData;

namespace landslide_filters {

// Particle positions and the arrays the filters need, read from a vtkDataSet's points.
struct ParticleCloud {
  std::vector<double> x, y, z;
  std::vector<double> volume;  // mass / density (per metre of width in plane strain)
  std::vector<double> mass;
  bool planar = true;          // all z equal: plane strain
  double zmin = 0.0, zmax = 0.0;
};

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

// The ground surface of the cloud as a height field on bins of width `bin` starting at `x0`:
// the highest particle of each bin plus half a spacing. Empty bins are interpolated.
struct HeightField {
  double x0 = 0.0, bin = 1.0;
  std::vector<double> top;
  double At(double x) const;  // linear interpolation, clamped at the ends
};
HeightField GroundSurface(const ParticleCloud& cloud, double bin, double spacing);

// Writes a named one-value array into field data (replacing one of the same name).
void SetFieldNumber(vtkFieldData* fd, const char* name, double value);

}  // namespace landslide_filters

#endif
