#include "VtuWriter.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "AtomicFile.hpp"

namespace landslide::app {

vtkNew<vtkDoubleArray> makeArray(const char* name, int components, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

void writeParticlesVtu(const ParticleSet& p, ParticleSelection which, const std::filesystem::path& path,
                       const SnapshotInfo& info, VtuEncoding encoding) {
  const std::size_t begin = which == ParticleSelection::Soil ? 0 : p.soilCount();
  const std::size_t end = which == ParticleSelection::Soil ? p.soilCount() : p.size();
  const vtkIdType n = static_cast<vtkIdType>(end - begin);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto velocity = makeArray("velocity", 3, n);
  auto displacement = makeArray("displacement", 3, n);
  auto stress = makeArray("stress", 6, n);  // VTK symmetric-tensor order: XX YY ZZ XY YZ XZ
  auto pressure = makeArray("pressure", 1, n);
  auto density = makeArray("density", 1, n);
  auto mass = makeArray("mass", 1, n);
  auto plastic = makeArray("plastic_strain", 1, n);
  auto plastic_rate = makeArray("plastic_strain_rate", 1, n);
  auto von_mises = makeArray("von_mises_plastic_strain", 1, n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("id");
  ids->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> kinds;
  kinds->SetName("kind");  // 0 soil, 1 fixed wall, 2 roller wall
  kinds->SetNumberOfTuples(n);

  for (vtkIdType i = 0; i < n; ++i) {
    const std::size_t a = begin + static_cast<std::size_t>(i);
    const Vec3& x = p.position[a];
    points->SetPoint(i, x.x(), x.y(), x.z());
    const Vec3 u = x - p.initial_position[a];
    velocity->SetTuple3(i, p.velocity[a].x(), p.velocity[a].y(), p.velocity[a].z());
    displacement->SetTuple3(i, u.x(), u.y(), u.z());
    const Mat3& s = p.stress[a];
    const double st[6] = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(1, 2), s(0, 2)};
    stress->SetTuple(i, st);
    pressure->SetValue(i, -s.trace() / 3.0);
    density->SetValue(i, p.density[a]);
    mass->SetValue(i, p.mass[a]);
    plastic->SetValue(i, p.plastic_strain[a]);
    plastic_rate->SetValue(i, p.plastic_strain_rate[a]);
    von_mises->SetValue(i, p.von_mises_plastic_strain[a]);
    ids->SetValue(i, p.id[a]);
    kinds->SetValue(i, static_cast<unsigned char>(p.kind[a]));
  }

  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  auto* pd = grid->GetPointData();
  pd->AddArray(velocity);
  pd->AddArray(displacement);
  pd->AddArray(stress);
  pd->AddArray(pressure);
  pd->AddArray(density);
  pd->AddArray(mass);
  pd->AddArray(plastic);
  pd->AddArray(plastic_rate);
  pd->AddArray(von_mises);
  pd->AddArray(ids);
  pd->AddArray(kinds);
  pd->SetActiveVectors("velocity");
  for (const auto& [name, value] : {std::pair<const char*, double>{"time_s", info.time_s},
                                    {"smoothing_length_m", info.smoothing_length_m},
                                    {"spacing_m", info.spacing_m},
                                    {"dimension", static_cast<double>(info.dimension)}}) {
    vtkNew<vtkDoubleArray> f;
    f->SetName(name);
    f->SetNumberOfTuples(1);
    f->SetValue(0, value);
    grid->GetFieldData()->AddArray(f);
  }
  pd->SetActiveScalars("pressure");

  writeGridFile(grid, path, encoding);
}

void writeXmlFile(vtkXMLWriter* writer, vtkDataObject* data, const std::filesystem::path& path, VtuEncoding encoding) {
  // Written to memory and then to disk by us: VTK 9.2's writer crashes (a double free in
  // DeletePositionArrays) when the disk fills up mid-file; a failed plain write is an error we handle.
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  if (encoding == VtuEncoding::AppendedRaw) {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
  } else {
    writer->SetDataModeToBinary();
  }
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("cannot write " + path.string() + " (VTK writer failed)");
  writeFileAtomically(path, writer->GetOutputString());
}

void writeGridFile(vtkUnstructuredGrid* grid, const std::filesystem::path& path, VtuEncoding encoding) {
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writeXmlFile(writer, grid, path, encoding);
}

void PvdCollection::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  x << std::setprecision(10);
  for (const auto& [t, f] : entries_)
    x << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(path_, x.str());
}

}  // namespace landslide::app
