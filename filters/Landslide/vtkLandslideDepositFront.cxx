#include "vtkLandslideDepositFront.h"

#include "LandslideParticleCloud.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include "landslide/coupling/DepositMeasures.hpp"
#include "landslide/dem/DemParticles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkLandslideDepositFront);

vtkLandslideDepositFront::vtkLandslideDepositFront()
  : GrainSize(0.0)
  , SliceThickness(0.0)
  , MinThickness(0.0)
  , InitialLength(0.0)
{
}

void vtkLandslideDepositFront::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GrainSize: " << this->GrainSize << "\n"
     << indent << "SliceThickness: " << this->SliceThickness << "\n"
     << indent << "MinThickness: " << this->MinThickness << "\n"
     << indent << "InitialLength: " << this->InitialLength << "\n";
}

int vtkLandslideDepositFront::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

namespace
{
// The grains as core's DemParticles (shape, position, orientation; the density does not enter the
// front), so that the front is measured by the very function the solver uses.
bool ReadGrains(vtkDataSet* input, landslide::dem::DemParticles& p, std::vector<double>& diameter)
{
  using landslide::Vec3;
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* axes = pd->GetArray("semi_axes");
  vtkDataArray* block = pd->GetArray("blockiness");
  vtkDataArray* quat = pd->GetArray("orientation");
  vtkDataArray* eq = pd->GetArray("equivalent_diameter");
  const bool shaped = axes && axes->GetNumberOfComponents() == 3 && block && quat &&
    quat->GetNumberOfComponents() == 4;
  if (!shaped && !(eq && eq->GetNumberOfComponents() == 1))
    return false;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    const Vec3 c(x[0], x[1], x[2]);
    if (shaped)
    {
      double a[3], q[4];
      axes->GetTuple(i, a);
      quat->GetTuple(i, q);
      p.add(landslide::dem::SuperQuadric(Vec3(a[0], a[1], a[2]), block->GetTuple1(i)), 1.0, c,
        landslide::dem::Quat(q[0], q[1], q[2], q[3]));
    }
    else
      p.add(landslide::dem::SuperQuadric::sphere(0.5 * eq->GetTuple1(i)), 1.0, c);
    diameter.push_back(eq ? eq->GetTuple1(i) : 2.0 * p.shape.back().equivalentRadius());
  }
  return true;
}
}

int vtkLandslideDepositFront::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace landslide_filters;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  landslide::dem::DemParticles grains;
  std::vector<double> diameter;
  if (input->GetNumberOfPoints() > 0 && !ReadGrains(input, grains, diameter))
  {
    vtkErrorMacro("the input needs the point arrays 'semi_axes', 'blockiness' and 'orientation' of DEM "
                  "grains, or their 'equivalent_diameter'");
    return 0;
  }
  const double slice =
    this->SliceThickness > 0 ? this->SliceThickness : FieldNumber(input, "slice_thickness_m", 0.0);
  if (!(slice > 0))
  {
    vtkErrorMacro("SliceThickness is 0 and the input has no field data 'slice_thickness_m': set it to "
                  "the scene's dem.slice_thickness");
    return 0;
  }
  double d = this->GrainSize > 0 ? this->GrainSize : FieldNumber(input, "grain_size_m", 0.0);
  if (!(d > 0) && !diameter.empty())
  {
    std::nth_element(diameter.begin(), diameter.begin() + diameter.size() / 2, diameter.end());
    d = diameter[diameter.size() / 2];
  }
  double time = FieldNumber(input, "time_s", 0.0);
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    time = input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());

  const landslide::coupling::DepositFront f =
    landslide::coupling::depositFront(grains, d, slice, this->MinThickness);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double L0 = this->InitialLength;
  const bool any = grains.size() > 0;
  SetOneRow(output, { { "time_s", time }, { "front_x_m", any ? f.x : nan },
    { "front_thickness_m", f.thickness }, { "detached_particles", static_cast<double>(f.detached) },
    { "final_height_m", landslide::coupling::highestTop(grains) },
    { "normalised_runout", any && L0 > 0 ? (f.x - L0) / L0 : nan } });
  return 1;
}
