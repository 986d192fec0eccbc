// The Landslide filters on synthetic particle clouds with known answers.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <functional>

#include "vtkLandslideDepositFront.h"
#include "vtkLandslideDepositGeometry.h"
#include "vtkLandslidePlasticStrainField.h"
#include "vtkLandslideRunout.h"
#include "vtkLandslideSlipSurface.h"

namespace {

constexpr double kDx = 0.25;

// Particles on a lattice of spacing kDx filling {x0 <= x <= x1, 0 <= y < top(x)}, with mass and density
// (plane strain: mass per metre) and the arrays the filters read.
vtkSmartPointer<vtkPolyData> lattice(double x0, double x1, const std::function<double(double)>& top,
                                     const std::function<double(double, double)>& rate = nullptr,
                                     const std::function<void(double, double, double*)>& displacement = nullptr) {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  auto make = [&](const char* name, int comps) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    pd->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  vtkDoubleArray* mass = make("mass", 1);
  vtkDoubleArray* rho = make("density", 1);
  vtkDoubleArray* r = make("plastic_strain_rate", 1);
  vtkDoubleArray* u = make("displacement", 3);
  vtkDoubleArray* v = make("velocity", 3);
  for (double x = x0 + 0.5 * kDx; x < x1; x += kDx)
    for (double y = 0.5 * kDx; y < top(x); y += kDx) {
      double d[3] = {0, 0, 0};
      if (displacement) displacement(x, y, d);
      pts->InsertNextPoint(x + d[0], y + d[1], 0.0);
      mass->InsertNextValue(2000.0 * kDx * kDx);
      rho->InsertNextValue(2000.0);
      r->InsertNextValue(rate ? rate(x, y) : 0.0);
      u->InsertNextTuple(d);
      const double zero[3] = {0, 0, 0};
      v->InsertNextTuple(zero);
    }
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) verts->InsertNextCell(1, &i);
  pd->SetVerts(verts);
  for (const auto& [name, value] : {std::pair{"spacing_m", kDx}, {"smoothing_length_m", 1.3 * kDx}}) {
    vtkNew<vtkDoubleArray> f;
    f->SetName(name);
    f->InsertNextValue(value);
    pd->GetFieldData()->AddArray(f);
  }
  return pd;
}

double slopeTop(double x) { return x < 15 ? 10.0 : (x < 35 ? 10.0 - (x - 15) / 2.0 : 0.0); }
double fieldOf(vtkDataObject* d, const char* name) { return d->GetFieldData()->GetArray(name)->GetTuple1(0); }

// Mean distance of the points of `pd` to a curve, given as a distance function.
double meanDistance(vtkPolyData* pd, const std::function<double(double, double)>& dist, bool band_only,
                    const std::function<double(double)>& top) {
  double sum = 0;
  int n = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double p[3];
    pd->GetPoint(i, p);
    if (band_only && top(p[0]) - p[1] < 2 * kDx) continue;  // the last step to the surface is an extension
    sum += std::abs(dist(p[0], p[1]));
    ++n;
  }
  return n ? sum / n : 1e9;
}

TEST(SlipSurface, CircularBandGivesBackItsCircle) {
  const double xc = 30.0, yc = 25.0, R = 24.0;  // through the crest and the face, 1 m above the base
  auto dist = [&](double x, double y) { return std::hypot(x - xc, y - yc) - R; };
  auto pd = lattice(0, 50, slopeTop, [&](double x, double y) { return 0.5 * std::exp(-std::pow(dist(x, y) / 0.4, 2)); });
  vtkNew<vtkLandslideSlipSurface> f;
  f->SetInputData(pd);
  f->Update();
  vtkPolyData* s = f->GetOutput(0);
  ASSERT_EQ(fieldOf(s, "found"), 1.0);
  const double mean = meanDistance(s, dist, false, slopeTop);
  std::printf("circular band: mean distance %.4f m (spacing %.2f), fit (%.2f, %.2f) R %.2f\n", mean, kDx,
              fieldOf(s, "fit_xc"), fieldOf(s, "fit_yc"), fieldOf(s, "fit_radius"));
  EXPECT_LT(mean, 0.5 * kDx);
  // Centre and radius of a short arc are ill-conditioned (they trade off along the arc); the arc is not.
  double worst = 0;
  for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i) {
    double p[3];
    s->GetPoint(i, p);
    worst = std::max(worst, std::abs(dist(p[0], p[1])));
  }
  EXPECT_LT(worst, kDx);
  // It reaches the free surface at both ends and bounds the mass above the circle.
  double a[3], b[3];
  s->GetPoint(0, a);
  s->GetPoint(s->GetNumberOfPoints() - 1, b);
  EXPECT_NEAR(a[1], slopeTop(a[0]), kDx);
  EXPECT_NEAR(b[1], slopeTop(b[0]), kDx);
  double expected = 0;  // lattice volume of the particles above the circle
  for (double x = 0.5 * kDx; x < 50; x += kDx)
    for (double y = 0.5 * kDx; y < slopeTop(x); y += kDx)
      if (dist(x, y) < 0 && x > a[0] && x < b[0]) expected += kDx * kDx;
  EXPECT_NEAR(fieldOf(s, "mobilised_volume_m3") / expected, 1.0, 0.05);
  EXPECT_NEAR(f->GetOutput(1)->GetNumberOfPoints() * kDx * kDx, fieldOf(s, "mobilised_volume_m3"), 1e-9);
}

TEST(SlipSurface, PlanarBandGivesBackItsPlane) {
  // A flat-topped block with a planar band dipping at 25 degrees.
  const double t = std::tan(25 * M_PI / 180), c = std::cos(25 * M_PI / 180);
  auto dist = [&](double x, double y) { return (y - (8.0 - t * (x - 5.0))) * c; };
  auto top = [](double) { return 10.0; };
  auto pd = lattice(0, 30, top, [&](double x, double y) { return 0.2 * std::exp(-std::pow(dist(x, y) / 0.4, 2)); });
  vtkNew<vtkLandslideSlipSurface> f;
  f->SetInputData(pd);
  f->Update();
  vtkPolyData* s = f->GetOutput(0);
  ASSERT_EQ(fieldOf(s, "found"), 1.0);
  const double mean = meanDistance(s, dist, false, top);
  std::printf("planar band: mean distance %.4f m\n", mean);

  EXPECT_LT(mean, 0.5 * kDx);
}

TEST(SlipSurface, NoSurfaceWithoutABand) {
  // A stable slope: tiny, diffuse plastic strain rate everywhere.
  auto pd = lattice(0, 50, slopeTop, [](double x, double y) { return 1e-4 * (1 + std::sin(x + y)); });
  vtkNew<vtkLandslideSlipSurface> f;
  f->SetInputData(pd);
  f->Update();
  EXPECT_EQ(fieldOf(f->GetOutput(0), "found"), 0.0);
  EXPECT_EQ(f->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(f->GetOutput(1)->GetNumberOfPoints(), 0);
}

TEST(DepositGeometry, TrapezoidVolumeWithin2Percent) {
  // A deposit 20 m long, 4 m thick on the left thinning to 1 m: area (4 + 1) / 2 * 20 = 50 m^2.
  auto top = [](double x) { return 4.0 - 3.0 * (x - 10.0) / 20.0; };
  auto pd = lattice(10, 30, top);
  vtkNew<vtkLandslideDepositGeometry> f;
  f->SetInputData(pd);
  f->Update();
  const double v = fieldOf(f->GetOutput(), "volume_m3");
  std::printf("deposit: volume %.3f m^3/m (exact 50), particles %.3f\n", v, fieldOf(f->GetOutput(), "particle_volume_m3"));
  EXPECT_NEAR(v / 50.0, 1.0, 0.02);
  EXPECT_NEAR(fieldOf(f->GetOutput(), "max_thickness_m"), 4.0, kDx);
  EXPECT_NEAR(fieldOf(f->GetOutput(), "length_m"), 20.0, kDx);
}

TEST(Runout, TranslatedBlockRunsOutByItsTranslation) {
  auto top = [](double) { return 2.0; };
  auto pd = lattice(0, 10, top, nullptr, [](double, double, double* d) { d[0] = 7.5; d[1] = -0.5; });
  vtkNew<vtkLandslideRunout> f;
  f->SetInputData(pd);
  f->Update();
  vtkTable* t = f->GetOutput();
  EXPECT_NEAR(fieldOf(t, "runout_distance_m"), 7.5, 1e-9);
  EXPECT_NEAR(fieldOf(t, "mass_fraction_beyond_toe"), 0.75, 1e-9);  // 7.5 of its 10 m passed its old front
  // Crown (top left of the source) to the tip (front, bottom of the block after a 0.5 m drop).
  const double fall = fieldOf(t, "fall_height_m"), reach = fieldOf(t, "reach_m");
  EXPECT_NEAR(std::atan2(fall, reach) * 180 / M_PI, fieldOf(t, "travel_angle_deg"), 1e-9);
  EXPECT_EQ(t->GetNumberOfRows(), 1);
}

// DEM grains d = 1 cm in a slice one grain thick, as `landslide run` writes them: a block 10 grains long
// and 5 high on x in [0, 0.1], a monolayer sheet of 10 grains ahead of it (its last grain an ellipsoid
// 8 x 4 x 4 mm, its long axis along x, or along y when turned a quarter about z) and one grain far ahead.
vtkSmartPointer<vtkUnstructuredGrid> grainsWithSheet(bool turned) {
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  auto make = [&](const char* name, int comps) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    g->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  vtkDoubleArray* axes = make("semi_axes", 3);
  vtkDoubleArray* block = make("blockiness", 1);
  vtkDoubleArray* quat = make("orientation", 4);
  pts->SetDataTypeToDouble();
  auto add = [&](double x, double y, double a, double b, const double* q) {
    pts->InsertNextPoint(x, y, 0.0);
    const double ax[3] = {a, b, b};
    axes->InsertNextTuple(ax);
    block->InsertNextValue(2.0);
    quat->InsertNextTuple(q);
  };
  const double identity[4] = {1, 0, 0, 0}, quarter[4] = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) add(0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005, 0.005, identity);
  // The sheet's centres sit off the bin edges (bins 2 cm wide from the median grain at x = 0.065).
  for (int i = 0; i < 9; ++i) add(0.1075 + 0.01 * i, 0.005, 0.005, 0.005, identity);
  add(0.1975, 0.004, 0.008, 0.004, turned ? quarter : identity);
  add(0.3, 0.005, 0.005, 0.005, identity);
  g->SetPoints(pts);
  vtkNew<vtkFieldData> fd;
  for (const auto& [name, value] : {std::pair{"slice_thickness_m", 0.01}, {"grain_size_m", 0.01}}) {
    vtkNew<vtkDoubleArray> f;
    f->SetName(name);
    f->InsertNextValue(value);
    g->GetFieldData()->AddArray(f);
  }
  return g;
}

TEST(DepositFront, SheetCountsUntilThickerThanItIsAskedFor) {
  // Two grains a bin: the sheet is 2 (pi/6) d^3 / (2 d d) = 0.52 d thick, over the rule's d/4.
  for (bool turned : {false, true}) {
    vtkNew<vtkLandslideDepositFront> f;
    f->SetInputData(grainsWithSheet(turned));
    f->SetInitialLength(0.1);
    f->Update();
    vtkTable* t = f->GetOutput();
    const double tip = turned ? 0.1975 + 0.004 : 0.1975 + 0.008;  // the ellipsoid's leading point
    EXPECT_NEAR(fieldOf(t, "front_x_m"), tip, 1e-12) << turned;
    EXPECT_NEAR(fieldOf(t, "normalised_runout"), (tip - 0.1) / 0.1, 1e-10);
    EXPECT_NEAR(fieldOf(t, "front_thickness_m"), 0.0025, 1e-15);
    EXPECT_NEAR(fieldOf(t, "detached_particles"), 1.0, 1e-12);  // the grain far ahead
    EXPECT_NEAR(fieldOf(t, "final_height_m"), 0.05, 1e-12);
    EXPECT_EQ(t->GetNumberOfRows(), 1);
  }
  // A deposit at least 6 mm thick: the sheet is not, and the mass ends at the block's front.
  vtkNew<vtkLandslideDepositFront> f;
  f->SetInputData(grainsWithSheet(false));
  f->SetMinThickness(0.006);
  f->Update();
  EXPECT_NEAR(fieldOf(f->GetOutput(), "front_x_m"), 0.1, 1e-12);
  EXPECT_NEAR(fieldOf(f->GetOutput(), "front_thickness_m"), 0.006, 1e-15);
  EXPECT_NEAR(fieldOf(f->GetOutput(), "detached_particles"), 11.0, 1e-12);
  EXPECT_TRUE(std::isnan(fieldOf(f->GetOutput(), "normalised_runout"))) << "no L0 given";
}

TEST(DepositFront, SliceThicknessIsNeeded) {
  auto g = grainsWithSheet(false);
  g->GetFieldData()->RemoveArray("slice_thickness_m");
  vtkNew<vtkLandslideDepositFront> f;
  f->SetInputData(g);
  f->GlobalWarningDisplayOff();  // the error is expected: keep it off the output
  f->Update();
  f->GlobalWarningDisplayOn();
  EXPECT_EQ(f->GetOutput()->GetNumberOfColumns(), 0);
  // Told the slice thickness, the same grains measure as with the field data.
  f->SetSliceThickness(0.01);
  f->Update();
  EXPECT_NEAR(fieldOf(f->GetOutput(), "front_x_m"), 0.1975 + 0.008, 1e-12);
}

TEST(PlasticStrainField, UniformFieldInsideAndMaskedOutside) {
  auto pd = lattice(0, 50, slopeTop, [](double, double) { return 0.02; });
  vtkNew<vtkLandslidePlasticStrainField> f;
  f->SetInputData(pd);
  f->SetSampleDimensions(101, 25, 1);
  f->Update();
  vtkImageData* img = f->GetOutput();
  vtkDataArray* rate = img->GetPointData()->GetArray("plastic_strain_rate");
  vtkDataArray* inside = img->GetPointData()->GetArray("inside_material");
  ASSERT_TRUE(rate && inside);
  int in = 0, out = 0;
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i) {
    double p[3];
    img->GetPoint(i, p);
    const bool deep = p[1] > kDx && p[1] < slopeTop(p[0]) - 2 * kDx && p[0] > 2 * kDx && p[0] < 50 - 2 * kDx;
    const bool far = p[1] > slopeTop(p[0]) + 1.0 || p[1] < -0.5;
    if (deep) {
      ++in;
      EXPECT_EQ(inside->GetTuple1(i), 1.0);
      EXPECT_NEAR(rate->GetTuple1(i), 0.02, 1e-6);  // Shepard-normalised: exact for a constant field
    }
    if (far) {
      ++out;
      EXPECT_EQ(inside->GetTuple1(i), 0.0);
      EXPECT_TRUE(std::isnan(rate->GetTuple1(i))) << "empty space reported as a value";
    }
  }
  EXPECT_GT(in, 100);
  EXPECT_GT(out, 100);
}

}  // namespace
