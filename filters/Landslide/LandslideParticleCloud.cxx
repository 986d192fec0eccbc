#include "LandslideParticleCloud.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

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

void SetFieldNumber(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

void SetOneRow(vtkTable* table, std::initializer_list<std::pair<const char*, double>> row) {
  for (const auto& [name, value] : row) {
    vtkNew<vtkDoubleArray> col;
    col->SetName(name);
    col->SetNumberOfTuples(1);
    col->SetValue(0, value);
    table->AddColumn(col);
    SetFieldNumber(table->GetFieldData(), name, value);
  }
}

}  // namespace landslide_filters
