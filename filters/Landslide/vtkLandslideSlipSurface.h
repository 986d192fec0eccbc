/**
 * @class vtkLandslideSlipSurface
 * @brief The slip surface along the band of highest plastic shear strain rate, and the mass above it.
 *
 * Paper, "Failure detection and slip surface estimation" (Figure 5a): the failure plane lies along the
 * region of highest equivalent plastic shear strain rate. The field (FieldName) is first smoothed over
 * the smoothing length; particles within SurfaceExclusion spacings of the free surface are left out (they
 * yield in tension, the thin band on top of Figure 3b). The band is the isocontour
 * value >= BandFraction x peak; a circle (or, if flatter, a line) is fitted to it, weighted by the field, and
 * the band's mid-surface is the weighted mean offset from that curve along its length, averaged over
 * MidSurfaceWindow spacings either side (the lattice makes the offset of one spacing's bin jump from bin to
 * bin, a staircase grains would catch on). The mid-surface is clipped to the soil and extended along the fitted curve to the free surface at both ends.
 *
 * Output 0: the slip surface (a polyline in plane strain; a triangulated strip across a 3D slice).
 * Output 1: the mobilised mass, the particles between the slip surface and the free surface.
 * Field data (both outputs): found (0/1), max_depth_m, length_m, area_m2, mobilised_volume_m3 (per
 * metre of width in plane strain), peak_value, fit_xc, fit_yc, fit_radius (NaN for a line).
 * No surface is reported (found = 0) when the peak of the smoothed field is below MinimumValue: a stable
 * slope gets none, not a spurious one.
 */
#ifndef vtkLandslideSlipSurface_h
#define vtkLandslideSlipSurface_h

#include "LandslideFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class LANDSLIDEFILTERS_EXPORT vtkLandslideSlipSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkLandslideSlipSurface* New();
  vtkTypeMacro(vtkLandslideSlipSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Point array that marks the band. Default "plastic_strain_rate".
  vtkSetStdStringFromCharMacro(FieldName);
  vtkGetCharFromStdStringMacro(FieldName);
  ///@}

  ///@{
  /// No slip surface below this peak of the smoothed field (1/s for the rate). Default 0.01.
  vtkSetClampMacro(MinimumValue, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumValue, double);
  ///@}

  ///@{
  /// The band is where the smoothed field is at least this fraction of its peak. Default 0.3.
  vtkSetClampMacro(BandFraction, double, 0.01, 1.0);
  vtkGetMacro(BandFraction, double);
  ///@}

  ///@{
  /// Depth below the free surface, in particle spacings, left out of the band. Default 2.
  vtkSetClampMacro(SurfaceExclusion, double, 0.0, 100.0);
  vtkGetMacro(SurfaceExclusion, double);
  ///@}

  ///@{
  /// Spacings either side over which the band's mean offset is averaged along the surface. Default 2.
  vtkSetClampMacro(MidSurfaceWindow, double, 0.0, 100.0);
  vtkGetMacro(MidSurfaceWindow, double);
  ///@}

  ///@{
  /// Particle spacing (m); 0 reads field data "spacing_m" or estimates it from the volumes. Default 0.
  vtkSetClampMacro(Spacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /// Radius of the smoothing of the field (m); 0 uses the smoothing length or 1.3 spacings. Default 0.
  vtkSetClampMacro(SmoothingRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingRadius, double);
  ///@}

protected:
  vtkLandslideSlipSurface();
  ~vtkLandslideSlipSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FieldName;
  double MinimumValue;
  double BandFraction;
  double SurfaceExclusion;
  double MidSurfaceWindow;
  double Spacing;
  double SmoothingRadius;

private:
  vtkLandslideSlipSurface(const vtkLandslideSlipSurface&) = delete;
  void operator=(const vtkLandslideSlipSurface&) = delete;
};

#endif
