#include "DemVtuWriter.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <stdexcept>


namespace landslide::app {

namespace {
void addField(vtkUnstructuredGrid* grid, const char* name, double v) {
  vtkNew<vtkDoubleArray> f;
  f->SetName(name);
  f->SetNumberOfTuples(1);
  f->SetValue(0, v);
  grid->GetFieldData()->AddArray(f);
}
void addTime(vtkUnstructuredGrid* grid, double t) { addField(grid, "time_s", t); }

}  // namespace

void writeDemParticlesVtu(const dem::DemParticles& p, const std::filesystem::path& path, double time_s,
                          VtuEncoding encoding, double slice_thickness, double grain_size) {
  const vtkIdType n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto velocity = makeArray("velocity", 3, n);
  auto omega = makeArray("angular_velocity", 3, n);
  auto quat = makeArray("orientation", 4, n);
  auto axes = makeArray("semi_axes", 3, n);
  auto block = makeArray("blockiness", 1, n);
  auto tensor = makeArray("shape_tensor", 9, n);
  auto diameter = makeArray("equivalent_diameter", 1, n);
  auto displacement = makeArray("displacement", 3, n);
  auto mass = makeArray("mass", 1, n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  ids->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& x = p.position[i];
    points->SetPoint(i, x.x(), x.y(), x.z());
    velocity->SetTuple3(i, p.velocity[i].x(), p.velocity[i].y(), p.velocity[i].z());
    omega->SetTuple3(i, p.angular_velocity[i].x(), p.angular_velocity[i].y(), p.angular_velocity[i].z());
    const auto& q = p.orientation[i];
    const double qv[4] = {q.w(), q.x(), q.y(), q.z()};
    quat->SetTuple(i, qv);
    const Vec3& a = p.shape[i].semiAxes();
    axes->SetTuple3(i, a.x(), a.y(), a.z());
    block->SetValue(i, p.shape[i].blockiness());
    const Mat3 R = q.toRotationMatrix();
    const Mat3 T = R * (2.0 * a).asDiagonal() * R.transpose();
    double t9[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t9[3 * r + c] = T(r, c);
    tensor->SetTuple(i, t9);
    diameter->SetValue(i, 2.0 * p.shape[i].equivalentRadius());
    const Vec3 u = x - p.initial_position[i];
    displacement->SetTuple3(i, u.x(), u.y(), u.z());
    mass->SetValue(i, p.mass[i]);
    ids->SetValue(i, p.id[i]);
  }
  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  auto* pd = grid->GetPointData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{velocity, omega, quat, axes, block, tensor, diameter,
                                                               displacement, mass, ids})
    pd->AddArray(a);
  pd->SetActiveVectors("velocity");
  pd->SetActiveTensors("shape_tensor");
  pd->SetActiveScalars("equivalent_diameter");
  addTime(grid, time_s);
  if (slice_thickness > 0) addField(grid, "slice_thickness_m", slice_thickness);
  if (grain_size > 0) addField(grid, "grain_size_m", grain_size);
  writeGridFile(grid, path, encoding);
}

void writeDemShapesVtu(const dem::DemParticles& p, const std::filesystem::path& path, double time_s,
                       VtuEncoding encoding, int m) {
  const int rows = m + 1, cols = 2 * m;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  auto speed = makeArray("speed", 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Mat3 R = p.orientation[i].toRotationMatrix();
    const vtkIdType base = points->GetNumberOfPoints();
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const double eta = -M_PI / 2 + M_PI * r / m, omega = -M_PI + 2 * M_PI * c / cols;
        const Vec3 x = p.position[i] + R * p.shape[i].surfacePoint(eta, omega);
        points->InsertNextPoint(x.x(), x.y(), x.z());
      }
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < cols; ++c) {
        const vtkIdType q[4] = {base + r * cols + c, base + r * cols + (c + 1) % cols,
                                base + (r + 1) * cols + (c + 1) % cols, base + (r + 1) * cols + c};
        cells->InsertNextCell(4, q);
        ids->InsertNextValue(p.id[i]);
        speed->InsertNextValue(p.velocity[i].norm());
      }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_QUAD, cells);
  grid->GetCellData()->AddArray(ids);
  grid->GetCellData()->AddArray(speed);
  addTime(grid, time_s);
  writeGridFile(grid, path, encoding);
}

}  // namespace landslide::app
