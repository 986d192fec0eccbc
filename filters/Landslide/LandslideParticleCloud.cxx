#include "LandslideParticleCloud.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landslide_filters {

bool ReadCloud(vtkDataSet* input, ParticleCloud& cloud) {
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0) return false;
  cloud.x.resize(n);
  cloud.y.resize(n);
  cloud.z.resize(n);
  cloud.volume.assign(n, 1.0);
  cloud.mass.assign(n, 1.0);
  double p[3];
  for (vtkIdType i = 0; i < n; ++i) {
    input->GetPoint(i, p);
    cloud.x[i] = p[0];
    cloud.y[i] = p[1];
    cloud.z[i] = p[2];
  }
  const auto [zlo, zhi] = std::minmax_element(cloud.z.begin(), cloud.z.end());
  cloud.zmin = *zlo;
  cloud.zmax = *zhi;
  cloud.planar = (*zhi - *zlo) < 1e-9;
  vtkDataArray* m = input->GetPointData()->GetArray("mass");
  vtkDataArray* rho = input->GetPointData()->GetArray("density");
  if (m && rho) {
    for (vtkIdType i = 0; i < n; ++i) {
      cloud.mass[i] = m->GetTuple1(i);
      const double r = rho->GetTuple1(i);
      cloud.volume[i] = r > 0.0 ? cloud.mass[i] / r : 0.0;
    }
  }
  return true;
}

std::vector<double> ReadScalar(vtkDataSet* input, const std::string& name) {
  std::vector<double> out;
  vtkDataArray* a = input->GetPointData()->GetArray(name.c_str());
  if (!a || a->GetNumberOfComponents() != 1) return out;
  out.resize(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) out[i] = a->GetTuple1(i);
  return out;
}

std::vector<double> ReadVector(vtkDataSet* input, const std::string& name) {
  std::vector<double> out;
  vtkDataArray* a = input->GetPointData()->GetArray(name.c_str());
  if (!a || a->GetNumberOfComponents() != 3) return out;
  out.resize(3 * a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) a->GetTuple(i, &out[3 * i]);
  return out;
}

double FieldNumber(vtkDataSet* input, const char* name, double fallback) {
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return (a && a->GetNumberOfTuples() > 0) ? a->GetTuple1(0) : fallback;
}

double EstimateSpacing(vtkDataSet* input, const ParticleCloud& cloud) {
  const double given = FieldNumber(input, "spacing_m", 0.0);
  if (given > 0.0) return given;
  double mean = 0.0;
  for (double v : cloud.volume) mean += v;
  mean /= std::max<std::size_t>(1, cloud.volume.size());
  return cloud.planar ? std::sqrt(mean) : std::cbrt(mean);
}

double HeightField::At(double x) const {
  if (top.empty()) return 0.0;
  const double u = (x - x0) / bin - 0.5;
  if (u <= 0.0) return top.front();
  const std::size_t i = static_cast<std::size_t>(u);
  if (i + 1 >= top.size()) return top.back();
  const double f = u - i;
  return (1.0 - f) * top[i] + f * top[i + 1];
}

HeightField GroundSurface(const ParticleCloud& cloud, double bin, double spacing) {
  HeightField h;
  const auto [xlo, xhi] = std::minmax_element(cloud.x.begin(), cloud.x.end());
  h.x0 = *xlo - 0.5 * spacing;
  h.bin = bin;
  const std::size_t nb = static_cast<std::size_t>(std::ceil((*xhi + 0.5 * spacing - h.x0) / bin)) + 1;
  const double none = std::numeric_limits<double>::lowest();
  h.top.assign(nb, none);
  for (std::size_t i = 0; i < cloud.x.size(); ++i) {
    const std::size_t b = std::min(nb - 1, static_cast<std::size_t>((cloud.x[i] - h.x0) / bin));
    h.top[b] = std::max(h.top[b], cloud.y[i] + 0.5 * spacing);
  }
  // Fill empty bins from their neighbours so the surface is continuous.
  for (std::size_t b = 0; b < nb; ++b) {
    if (h.top[b] != none) continue;
    std::size_t l = b, r = b;
    while (l > 0 && h.top[l] == none) --l;
    while (r + 1 < nb && h.top[r] == none) ++r;
    const bool hl = h.top[l] != none, hr = h.top[r] != none;
    h.top[b] = hl && hr ? h.top[l] + (h.top[r] - h.top[l]) * double(b - l) / double(r - l)
                        : (hl ? h.top[l] : (hr ? h.top[r] : 0.0));
  }
  return h;
}

void SetFieldNumber(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

}  // namespace landslide_filters
