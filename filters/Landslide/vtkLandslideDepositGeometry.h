/**
 * @class vtkLandslideDepositGeometry
 * @brief Free-surface profile, volume, thickness and centre-of-mass travel of a deposit.
 *
 * For the particles at rest (speed below SpeedThreshold; SPH or DEM alike) the output is the deposit's
 * free-surface profile: a polyline over bins of one particle spacing, each at the top of its highest
 * particle. Field data: volume_m3 (the profile integrated above Base, times the slice width; per metre
 * in plane strain), particle_volume_m3 (sum of mass / density), max_thickness_m, length_m (extent along
 * x), com_x_m, com_y_m, com_travel_m and com_travel_horizontal_m (from the "displacement" array when
 * present), particles_at_rest, particles_moving.
 */
#ifndef vtkLandslideDepositGeometry_h
#define vtkLandslideDepositGeometry_h

#include "LandslideFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class LANDSLIDEFILTERS_EXPORT vtkLandslideDepositGeometry : public vtkPolyDataAlgorithm
{
public:
  static vtkLandslideDepositGeometry* New();
  vtkTypeMacro(vtkLandslideDepositGeometry, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Elevation the thickness and volume are measured from (m). Default 0.
  vtkSetMacro(Base, double);
  vtkGetMacro(Base, double);
  ///@}

  ///@{
  /// Particles faster than this (m/s) are not part of the deposit. Default: no limit.
  vtkSetClampMacro(SpeedThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SpeedThreshold, double);
  ///@}

  ///@{
  /// Particle spacing (m); 0 reads field data "spacing_m" or estimates it. Default 0.
  vtkSetClampMacro(Spacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Spacing, double);
  ///@}

protected:
  vtkLandslideDepositGeometry();
  ~vtkLandslideDepositGeometry() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Base;
  double SpeedThreshold;
  double Spacing;

private:
  vtkLandslideDepositGeometry(const vtkLandslideDepositGeometry&) = delete;
  void operator=(const vtkLandslideDepositGeometry&) = delete;
};

#endif
