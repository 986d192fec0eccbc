#include "vtkLandslideDepositGeometry.h"

#include "LandslideParticleCloud.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkLandslideDepositGeometry);

vtkLandslideDepositGeometry::vtkLandslideDepositGeometry()
  : Base(0.0)
  , SpeedThreshold(VTK_DOUBLE_MAX)
  , Spacing(0.0)
{
}

void vtkLandslideDepositGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Base: " << this->Base << "\n"
     << indent << "SpeedThreshold: " << this->SpeedThreshold << "\n"
     << indent << "Spacing: " << this->Spacing << "\n";
}

int vtkLandslideDepositGeometry::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLandslideDepositGeometry::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace landslide_filters;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  ParticleCloud all;
  if (!ReadCloud(input, all))
    return 1;
  const double dx = this->Spacing > 0.0 ? this->Spacing : EstimateSpacing(input, all);
  const std::vector<double> vel = ReadVector(input, "velocity");
  const std::vector<double> disp = ReadVector(input, "displacement");

  // The particles at rest.
  ParticleCloud rest;
  rest.planar = all.planar;
  rest.zmin = all.zmin;
  rest.zmax = all.zmax;
  double mass = 0, cx = 0, cy = 0, ux = 0, uy = 0, uz = 0, volume_particles = 0;
  std::size_t moving = 0;
  for (std::size_t i = 0; i < all.x.size(); ++i) {
    if (!vel.empty() && std::hypot(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]) > this->SpeedThreshold) {
      ++moving;
      continue;
    }
    rest.x.push_back(all.x[i]);
    rest.y.push_back(all.y[i]);
    rest.z.push_back(all.z[i]);
    rest.volume.push_back(all.volume[i]);
    rest.mass.push_back(all.mass[i]);
    const double m = all.mass[i];
    mass += m;
    cx += m * all.x[i];
    cy += m * all.y[i];
    volume_particles += all.volume[i];
    if (!disp.empty()) {
      ux += m * disp[3 * i];
      uy += m * disp[3 * i + 1];
      uz += m * disp[3 * i + 2];
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  SetFieldNumber(fd, "particles_at_rest", static_cast<double>(rest.x.size()));
  SetFieldNumber(fd, "particles_moving", static_cast<double>(moving));
  if (rest.x.empty())
    return 1;

  const HeightField top = GroundSurface(rest, dx, dx);
  // Only bins that hold particles make the profile (the fill between deposits is not deposit).
  std::vector<char> occupied(top.top.size(), 0);
  for (double x : rest.x)
    occupied[std::min(top.top.size() - 1, static_cast<std::size_t>((x - top.x0) / top.bin))] = 1;
  const double width = rest.planar ? 1.0 : (rest.zmax - rest.zmin + dx);
  double area = 0, thickness = 0, xmin = 1e300, xmax = -1e300;
  vtkNew<vtkPoints> pts;
  for (std::size_t b = 0; b < top.top.size(); ++b) {
    if (!occupied[b])
      continue;
    const double h = std::max(0.0, top.top[b] - this->Base);
    area += h * top.bin;
    thickness = std::max(thickness, h);
    const double x = top.x0 + (b + 0.5) * top.bin;
    xmin = std::min(xmin, x - 0.5 * top.bin);
    xmax = std::max(xmax, x + 0.5 * top.bin);
    pts->InsertNextPoint(x, top.top[b], rest.zmin);
  }
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids(pts->GetNumberOfPoints());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<vtkIdType>(i);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  output->SetPoints(pts);
  output->SetLines(lines);

  SetFieldNumber(fd, "volume_m3", area * width);
  SetFieldNumber(fd, "particle_volume_m3", volume_particles);
  SetFieldNumber(fd, "max_thickness_m", thickness);
  SetFieldNumber(fd, "length_m", xmax - xmin);
  SetFieldNumber(fd, "com_x_m", cx / mass);
  SetFieldNumber(fd, "com_y_m", cy / mass);
  SetFieldNumber(fd, "com_travel_m", std::sqrt(ux * ux + uy * uy + uz * uz) / mass);
  SetFieldNumber(fd, "com_travel_horizontal_m", std::abs(ux) / mass);
  return 1;
}
