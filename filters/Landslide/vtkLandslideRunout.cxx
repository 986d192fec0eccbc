#include "vtkLandslideRunout.h"

#include "LandslideParticleCloud.h"

#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkLandslideRunout);

vtkLandslideRunout::vtkLandslideRunout()
  : MovingThreshold(0.05)
  , ToePosition(0.0)
  , UseToePosition(false)
{
}

void vtkLandslideRunout::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MovingThreshold: " << this->MovingThreshold << "\n"
     << indent << "ToePosition: " << this->ToePosition << "\n"
     << indent << "UseToePosition: " << this->UseToePosition << "\n";
}

int vtkLandslideRunout::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLandslideRunout::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace landslide_filters;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  ParticleCloud cloud;
  ReadCloud(input, cloud);
  const std::vector<double> disp = ReadVector(input, "displacement");
  if (!cloud.x.empty() && disp.empty())
  {
    vtkErrorMacro("the input needs the point array 'displacement' (current minus initial position)");
    return 0;
  }
  double time = FieldNumber(input, "time_s", 0.0);
  if (input && input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
    time = input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());

  // The mobilised mass and its travel direction.
  std::vector<std::size_t> moved;
  double ux = 0, total_mass = 0;
  for (std::size_t i = 0; i < cloud.x.size(); ++i)
    if (std::hypot(disp[3 * i], disp[3 * i + 1], disp[3 * i + 2]) > this->MovingThreshold)
    {
      moved.push_back(i);
      ux += cloud.mass[i] * disp[3 * i];
      total_mass += cloud.mass[i];
    }
  const double dir = ux >= 0 ? 1.0 : -1.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double front = nan, front0 = nan, crown_x = nan, crown_y = -1e300, tip_y = nan, beyond = 0;
  for (std::size_t i : moved)
  {
    const double x0 = cloud.x[i] - disp[3 * i];
    const double y0 = cloud.y[i] - disp[3 * i + 1];
    if (std::isnan(front) || dir * cloud.x[i] > dir * front)
    {
      front = cloud.x[i];
      tip_y = cloud.y[i];
    }
    if (std::isnan(front0) || dir * x0 > dir * front0)
      front0 = x0;
    if (y0 > crown_y)
    {
      crown_y = y0;
      crown_x = x0;
    }
  }
  const double toe = this->UseToePosition ? this->ToePosition : front0;
  for (std::size_t i : moved)
    if (dir * cloud.x[i] > dir * toe)
      beyond += cloud.mass[i];
  const double runout = moved.empty() ? 0.0 : dir * (front - front0);
  const double fall = moved.empty() ? 0.0 : crown_y - tip_y;
  const double reach = moved.empty() ? 0.0 : dir * (front - crown_x);
  const double angle = reach > 0 ? std::atan2(fall, reach) * 180.0 / M_PI : nan;

  SetOneRow(output, { { "time_s", time }, { "front_x_m", front },
    { "runout_distance_m", runout }, { "travel_angle_deg", angle }, { "fall_height_m", fall },
    { "reach_m", reach }, { "mass_fraction_beyond_toe", total_mass > 0 ? beyond / total_mass : 0.0 },
    { "mobilised_particles", static_cast<double>(moved.size()) } });
  return 1;
}
