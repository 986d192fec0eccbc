#include "vtkLandslideSlipSurface.h"

#include "LandslideParticleCloud.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkLandslideSlipSurface);

namespace {

struct Pt {
  double x, y;
};

// A reference curve fitted to the band: a circle, or a line where the band is flatter than any circle.
struct Curve {
  bool circle = true;
  double cx = 0, cy = 0, r = 0;         // circle
  double px = 0, py = 0, dx = 1, dy = 0;  // line through p with unit direction d
  double mean_angle = 0;                // the band's central angle about the circle centre
  // Arc parameter and signed normal offset of a point.
  void Project(double x, double y, double& s, double& n) const {
    if (circle) {
      double a = std::atan2(y - cy, x - cx) - mean_angle;
      while (a > M_PI) a -= 2 * M_PI;
      while (a < -M_PI) a += 2 * M_PI;
      s = a * r;
      n = std::hypot(x - cx, y - cy) - r;
    } else {
      s = (x - px) * dx + (y - py) * dy;
      n = -(x - px) * dy + (y - py) * dx;
    }
  }
  Pt At(double s, double n) const {
    if (circle) {
      const double a = mean_angle + s / r;
      return { cx + (r + n) * std::cos(a), cy + (r + n) * std::sin(a) };
    }
    return { px + s * dx - n * dy, py + s * dy + n * dx };
  }
};

double WeightedCircleFit(const std::vector<Pt>& p, const std::vector<double>& w, Curve& c) {
  // Algebraic (Kasa) fit for a start, then Gauss-Newton on the geometric distance.
  double A[3][3] = { { 0 } }, b[3] = { 0 };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double row[3] = { p[i].x, p[i].y, 1.0 };
    const double rhs = -(p[i].x * p[i].x + p[i].y * p[i].y);
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) A[j][k] += w[i] * row[j] * row[k];
      b[j] += w[i] * row[j] * rhs;
    }
  }
  double sol[3];
  vtkMath::LinearSolve3x3(A, b, sol);
  c.circle = true;
  c.cx = -0.5 * sol[0];
  c.cy = -0.5 * sol[1];
  c.r = std::sqrt(std::max(0.0, c.cx * c.cx + c.cy * c.cy - sol[2]));
  for (int it = 0; it < 20 && std::isfinite(c.r); ++it) {
    double N[3][3] = { { 0 } }, g[3] = { 0 };
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = std::max(1e-12, std::hypot(p[i].x - c.cx, p[i].y - c.cy));
      const double res = d - c.r;
      const double J[3] = { -(p[i].x - c.cx) / d, -(p[i].y - c.cy) / d, -1.0 };
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) N[j][k] += w[i] * J[j] * J[k];
        g[j] -= w[i] * J[j] * res;
      }
    }
    double step[3];
    vtkMath::LinearSolve3x3(N, g, step);
    c.cx += step[0];
    c.cy += step[1];
    c.r += step[2];
    if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) < 1e-10 * c.r) break;
  }
  double sw = 0, se = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double e = std::hypot(p[i].x - c.cx, p[i].y - c.cy) - c.r;
    sw += w[i];
    se += w[i] * e * e;
    sx += w[i] * (p[i].x - c.cx);
    sy += w[i] * (p[i].y - c.cy);
  }
  c.mean_angle = std::atan2(sy, sx);
  return std::isfinite(c.r) ? std::sqrt(se / sw) : std::numeric_limits<double>::infinity();
}

double WeightedLineFit(const std::vector<Pt>& p, const std::vector<double>& w, Curve& c) {
  double sw = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sw += w[i], mx += w[i] * p[i].x, my += w[i] * p[i].y;
  mx /= sw;
  my /= sw;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ux = p[i].x - mx, uy = p[i].y - my;
    sxx += w[i] * ux * ux;
    sxy += w[i] * ux * uy;
    syy += w[i] * uy * uy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // principal direction
  c.circle = false;
  c.px = mx;
  c.py = my;
  c.dx = std::cos(angle);
  c.dy = std::sin(angle);
  double se = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double e = -(p[i].x - mx) * c.dy + (p[i].y - my) * c.dx;
    se += w[i] * e * e;
  }
  return std::sqrt(se / sw);
}

}  // namespace

vtkLandslideSlipSurface::vtkLandslideSlipSurface()
  : FieldName("plastic_strain_rate")
  , MinimumValue(0.01)
  , BandFraction(0.3)
  , SurfaceExclusion(2.0)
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
                  const Curve* c) {
    for (vtkPolyData* out : { surface, mobilised }) {
      vtkFieldData* fd = out->GetFieldData();
      SetFieldNumber(fd, "found", found ? 1 : 0);
      SetFieldNumber(fd, "max_depth_m", depth);
      SetFieldNumber(fd, "length_m", length);
      SetFieldNumber(fd, "area_m2", area);
      SetFieldNumber(fd, "mobilised_volume_m3", volume);
      SetFieldNumber(fd, "peak_value", peak);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      SetFieldNumber(fd, "fit_xc", c && c->circle ? c->cx : nan);
      SetFieldNumber(fd, "fit_yc", c && c->circle ? c->cy : nan);
      SetFieldNumber(fd, "fit_radius", c && c->circle ? c->r : nan);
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
  const double dx = this->Spacing > 0.0 ? this->Spacing : EstimateSpacing(input, cloud);
  const double radius = this->SmoothingRadius > 0.0 ? this->SmoothingRadius
                                                     : FieldNumber(input, "smoothing_length_m", 1.3 * dx);
  const vtkIdType n = static_cast<vtkIdType>(cloud.x.size());

  // Smooth the field over the x-y projection (a 3D slice is averaged across its width).
  vtkNew<vtkPoints> projected;
  projected->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) projected->SetPoint(i, cloud.x[i], cloud.y[i], 0.0);
  vtkNew<vtkPolyData> cloud2d;
  cloud2d->SetPoints(projected);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud2d);
  locator->BuildLocator();
  std::vector<double> smooth(n, 0.0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < n; ++i) {
    locator->FindPointsWithinRadius(radius, cloud.x[i], cloud.y[i], 0.0, ids);
    double sw = 0, sv = 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const vtkIdType j = ids->GetId(k);
      const double q = std::hypot(cloud.x[j] - cloud.x[i], cloud.y[j] - cloud.y[i]) / radius;
      const double wgt = cloud.volume[j] * (1 - q) * (1 - q);
      sw += wgt;
      sv += wgt * field[j];
    }
    smooth[i] = sw > 0 ? sv / sw : field[i];
  }

  const HeightField ground = GroundSurface(cloud, dx, dx);
  double peak = 0.0;
  std::vector<char> candidate(n, 0);
  for (vtkIdType i = 0; i < n; ++i) {
    candidate[i] = ground.At(cloud.x[i]) - cloud.y[i] >= this->SurfaceExclusion * dx;
    if (candidate[i]) peak = std::max(peak, smooth[i]);
  }
  if (!(peak >= this->MinimumValue)) {
    report(false, 0, 0, 0, 0, peak, nullptr);
    return 1;
  }
  std::vector<Pt> band;
  std::vector<double> w;
  for (vtkIdType i = 0; i < n; ++i)
    if (candidate[i] && smooth[i] >= this->BandFraction * peak) {
      band.push_back({ cloud.x[i], cloud.y[i] });
      w.push_back(smooth[i] * cloud.volume[i]);
    }
  if (band.size() < 5) {
    report(false, 0, 0, 0, 0, peak, nullptr);
    return 1;
  }

  Curve circle, line;
  const double e_circle = WeightedCircleFit(band, w, circle);
  const double e_line = WeightedLineFit(band, w, line);
  double extent = 0;
  for (const Pt& p : band) extent = std::max(extent, std::hypot(p.x - band[0].x, p.y - band[0].y));
  const Curve curve = (e_circle < e_line && circle.r < 50.0 * extent) ? circle : line;

  // Mid-surface: weighted mean normal offset per arc-length bin of one spacing.
  std::map<long, std::pair<double, double>> bins;  // bin -> (sum w n, sum w)
  for (std::size_t i = 0; i < band.size(); ++i) {
    double s, nn;
    curve.Project(band[i].x, band[i].y, s, nn);
    auto& acc = bins[std::lround(std::floor(s / dx))];
    acc.first += w[i] * nn;
    acc.second += w[i];
  }
  // Bins cut short by the free surface, the base or the band's ends hold a lopsided part of the band:
  // they are left to the extension along the fitted curve.
  std::vector<double> weights;
  double sum_wn = 0, sum_w = 0;
  for (const auto& [b, acc] : bins) {
    weights.push_back(acc.second);
    sum_wn += acc.first;
    sum_w += acc.second;
  }
  std::nth_element(weights.begin(), weights.begin() + weights.size() / 2, weights.end());
  const double typical = weights[weights.size() / 2];
  const double mean_offset = sum_wn / sum_w;
  std::vector<Pt> mid;
  for (const auto& [b, acc] : bins)
    if (acc.second >= 0.5 * typical) mid.push_back(curve.At((b + 0.5) * dx, acc.first / acc.second));
  // Clip to the soil: the band's mid-surface must lie below the free surface.
  mid.erase(std::remove_if(mid.begin(), mid.end(), [&](const Pt& p) { return p.y > ground.At(p.x); }), mid.end());
  if (mid.size() < 2) {
    report(false, 0, 0, 0, 0, peak, &curve);
    return 1;
  }
  // Extend along the fitted curve (at the band's mean offset) to the free surface at both ends; an
  // extension that leaves through the bottom of the soil stops there.
  const double xlo = ground.x0, xhi = ground.x0 + ground.bin * ground.top.size();
  const double bottom = *std::min_element(cloud.y.begin(), cloud.y.end()) - 0.5 * dx;
  auto extend = [&](const Pt& from, double direction) {
    std::vector<Pt> ext;
    double s, nn;
    curve.Project(from.x, from.y, s, nn);
    nn = mean_offset;
    Pt prev = from;
    for (int k = 1; k < 4000; ++k) {
      const Pt p = curve.At(s + direction * k * 0.25 * dx, nn);
      if (p.x < xlo || p.x > xhi || p.y < bottom) break;
      if (p.y >= ground.At(p.x)) {  // crossed the free surface: interpolate the crossing
        const double f0 = ground.At(prev.x) - prev.y, f1 = ground.At(p.x) - p.y;
        const double t = f0 / std::max(1e-12, f0 - f1);
        const double ex = prev.x + t * (p.x - prev.x);
        ext.push_back({ ex, ground.At(ex) });
        break;
      }
      ext.push_back(p);
      prev = p;
    }
    return ext;
  };
  std::vector<Pt> before = extend(mid.front(), -1.0), after = extend(mid.back(), +1.0);
  std::vector<Pt> line_pts(before.rbegin(), before.rend());
  line_pts.insert(line_pts.end(), mid.begin(), mid.end());
  line_pts.insert(line_pts.end(), after.begin(), after.end());
  if (line_pts.front().x > line_pts.back().x) std::reverse(line_pts.begin(), line_pts.end());

  // Geometry numbers.
  double length = 0, depth = 0;
  for (std::size_t i = 0; i < line_pts.size(); ++i) {
    if (i) length += std::hypot(line_pts[i].x - line_pts[i - 1].x, line_pts[i].y - line_pts[i - 1].y);
    depth = std::max(depth, ground.At(line_pts[i].x) - line_pts[i].y);
  }
  auto slipY = [&](double x) {  // the polyline as a function of x (slip surfaces run across the slope)
    for (std::size_t i = 1; i < line_pts.size(); ++i)
      if (x <= line_pts[i].x) {
        const double span = line_pts[i].x - line_pts[i - 1].x;
        const double t = span > 0 ? (x - line_pts[i - 1].x) / span : 0.0;
        return line_pts[i - 1].y + t * (line_pts[i].y - line_pts[i - 1].y);
      }
    return line_pts.back().y;
  };
  const double width = cloud.planar ? 1.0 : (cloud.zmax - cloud.zmin + dx);

  // Output 0: the surface.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  if (cloud.planar) {
    for (const Pt& p : line_pts) pts->InsertNextPoint(p.x, p.y, cloud.zmin);
    std::vector<vtkIdType> poly(line_pts.size());
    for (std::size_t i = 0; i < poly.size(); ++i) poly[i] = static_cast<vtkIdType>(i);
    cells->InsertNextCell(static_cast<vtkIdType>(poly.size()), poly.data());
    surface->SetPoints(pts);
    surface->SetLines(cells);
  } else {
    const double z0 = cloud.zmin - 0.5 * dx, z1 = cloud.zmax + 0.5 * dx;
    for (const Pt& p : line_pts) {
      pts->InsertNextPoint(p.x, p.y, z0);
      pts->InsertNextPoint(p.x, p.y, z1);
    }
    for (vtkIdType i = 0; i + 1 < static_cast<vtkIdType>(line_pts.size()); ++i) {
      const vtkIdType a[3] = { 2 * i, 2 * i + 2, 2 * i + 1 }, b[3] = { 2 * i + 1, 2 * i + 2, 2 * i + 3 };
      cells->InsertNextCell(3, a);
      cells->InsertNextCell(3, b);
    }
    surface->SetPoints(pts);
    surface->SetPolys(cells);
  }

  // Output 1: the mobilised mass.
  vtkNew<vtkIdList> inside;
  double volume = 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (cloud.x[i] >= line_pts.front().x && cloud.x[i] <= line_pts.back().x && cloud.y[i] > slipY(cloud.x[i])) {
      inside->InsertNextId(i);
      volume += cloud.volume[i];
    }
  vtkNew<vtkPoints> mpts;
  mpts->SetNumberOfPoints(inside->GetNumberOfIds());
  vtkNew<vtkCellArray> verts;
  mobilised->GetPointData()->CopyAllocate(input->GetPointData(), inside->GetNumberOfIds());
  for (vtkIdType k = 0; k < inside->GetNumberOfIds(); ++k) {
    const vtkIdType i = inside->GetId(k);
    mpts->SetPoint(k, cloud.x[i], cloud.y[i], cloud.z[i]);
    mobilised->GetPointData()->CopyData(input->GetPointData(), i, k);
    verts->InsertNextCell(1, &k);
  }
  mobilised->SetPoints(mpts);
  mobilised->SetVerts(verts);
  report(true, depth, length, length * width, volume, peak, &curve);
  return 1;
}
