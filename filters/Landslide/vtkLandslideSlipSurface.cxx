#include "vtkLandslideSlipSurface.h"

#include "LandslideParticleCloud.h"
#include "landslide/coupling/SlipSurface.hpp"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkLandslideSlipSurface);

vtkLandslideSlipSurface::vtkLandslideSlipSurface()
  : FieldName("plastic_strain_rate")
  , MinimumValue(0.01)
  , BandFraction(0.3)
  , SurfaceExclusion(2.0)
  , MidSurfaceWindow(2.0)
  , Spacing(0.0)
  , SmoothingRadius(0.0)
{
  this->SetNumberOfOutputPorts(2);
}

void vtkLandslideSlipSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldName: " << this->FieldName << "\n"
     << indent << "MinimumValue: " << this->MinimumValue << "\n"
     << indent << "BandFraction: " << this->BandFraction << "\n"
     << indent << "SurfaceExclusion: " << this->SurfaceExclusion << "\n"
     << indent << "MidSurfaceWindow: " << this->MidSurfaceWindow << "\n"
     << indent << "Spacing: " << this->Spacing << "\n"
     << indent << "SmoothingRadius: " << this->SmoothingRadius << "\n";
}

int vtkLandslideSlipSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLandslideSlipSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace landslide_filters;
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* mobilised = vtkPolyData::GetData(outputVector, 1);
  auto report = [&](bool found, double depth, double length, double area, double volume, double peak,
                  const landslide::coupling::SlipSurface* c) {
    for (vtkPolyData* out : { surface, mobilised }) {
      vtkFieldData* fd = out->GetFieldData();
      SetFieldNumber(fd, "found", found ? 1 : 0);
      SetFieldNumber(fd, "max_depth_m", depth);
      SetFieldNumber(fd, "length_m", length);
      SetFieldNumber(fd, "area_m2", area);
      SetFieldNumber(fd, "mobilised_volume_m3", volume);
      SetFieldNumber(fd, "peak_value", peak);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      SetFieldNumber(fd, "fit_xc", c && c->circle ? c->xc : nan);
      SetFieldNumber(fd, "fit_yc", c && c->circle ? c->yc : nan);
      SetFieldNumber(fd, "fit_radius", c && c->circle ? c->radius : nan);
    }
  };

  ParticleCloud cloud;
  if (!ReadCloud(input, cloud)) {
    report(false, 0, 0, 0, 0, 0, nullptr);
    return 1;
  }
  const std::vector<double> field = ReadScalar(input, this->FieldName);
  if (field.empty()) {
    vtkErrorMacro("the input has no scalar point array '" << this->FieldName << "'");
    return 0;
  }
  landslide::coupling::SlipSurfaceSettings settings;
  settings.minimum_value = this->MinimumValue;
  settings.band_fraction = this->BandFraction;
  settings.surface_exclusion = this->SurfaceExclusion;
  settings.mid_surface_window = this->MidSurfaceWindow;
  settings.spacing = this->Spacing > 0.0 ? this->Spacing : EstimateSpacing(input, cloud);
  settings.smoothing_radius = this->SmoothingRadius > 0.0
    ? this->SmoothingRadius
    : FieldNumber(input, "smoothing_length_m", 1.3 * settings.spacing);
  const landslide::coupling::SlipSurface s = landslide::coupling::findSlipSurface(cloud, field, settings);
  if (!s.found) {
    report(false, 0, 0, 0, 0, s.peak_value, nullptr);
    return 1;
  }
  const double dx = s.spacing;
  const double width = cloud.planar ? 1.0 : (cloud.zmax - cloud.zmin + dx);

  // Output 0: the surface.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  if (cloud.planar) {
    for (const auto& p : s.points) pts->InsertNextPoint(p.x, p.y, cloud.zmin);
    std::vector<vtkIdType> poly(s.points.size());
    for (std::size_t i = 0; i < poly.size(); ++i) poly[i] = static_cast<vtkIdType>(i);
    cells->InsertNextCell(static_cast<vtkIdType>(poly.size()), poly.data());
    surface->SetPoints(pts);
    surface->SetLines(cells);
  } else {
    const double z0 = cloud.zmin - 0.5 * dx, z1 = cloud.zmax + 0.5 * dx;
    for (const auto& p : s.points) {
      pts->InsertNextPoint(p.x, p.y, z0);
      pts->InsertNextPoint(p.x, p.y, z1);
    }
    for (vtkIdType i = 0; i + 1 < static_cast<vtkIdType>(s.points.size()); ++i) {
      const vtkIdType a[3] = { 2 * i, 2 * i + 2, 2 * i + 1 }, b[3] = { 2 * i + 1, 2 * i + 2, 2 * i + 3 };
      cells->InsertNextCell(3, a);
      cells->InsertNextCell(3, b);
    }
    surface->SetPoints(pts);
    surface->SetPolys(cells);
  }

  // Output 1: the mobilised mass.
  const vtkIdType m = static_cast<vtkIdType>(s.mobilised.size());
  vtkNew<vtkPoints> mpts;
  mpts->SetNumberOfPoints(m);
  vtkNew<vtkCellArray> verts;
  mobilised->GetPointData()->CopyAllocate(input->GetPointData(), m);
  for (vtkIdType k = 0; k < m; ++k) {
    const vtkIdType i = static_cast<vtkIdType>(s.mobilised[k]);
    mpts->SetPoint(k, cloud.x[i], cloud.y[i], cloud.z[i]);
    mobilised->GetPointData()->CopyData(input->GetPointData(), i, k);
    verts->InsertNextCell(1, &k);
  }
  mobilised->SetPoints(mpts);
  mobilised->SetVerts(verts);
  report(true, s.max_depth, s.length, s.length * width, s.mobilised_volume, s.peak_value, &s);
  return 1;
}
