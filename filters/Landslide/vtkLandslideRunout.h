/**
 * @class vtkLandslideRunout
 * @brief Run-out distance, front position, travel angle and mass beyond the toe.
 *
 * Works on one particle state that carries a "displacement" point array (current minus initial position,
 * as `landslide run` writes it), so the initial state is known without a second input. The mobilised
 * particles are those displaced more than MovingThreshold. Along the travel direction (the sign of their
 * mean horizontal displacement), the front is the furthest mobilised particle; the run-out distance is the
 * front's advance over its initial position; the travel angle (Fahrboeschung) is atan(fall height /
 * horizontal reach) from the highest initial point of the mobilised mass (the crown) to the front; the
 * fraction of mass beyond the toe counts mobilised mass past ToePosition (default: the initial front).
 * Output: a one-row table (time_s, front_x_m, runout_distance_m, travel_angle_deg, fall_height_m,
 * reach_m, mass_fraction_beyond_toe, mobilised_particles), also as field data; "Plot Data Over Time" on
 * it gives the front position over time of a temporal input.
 */
#ifndef vtkLandslideRunout_h
#define vtkLandslideRunout_h

#include "LandslideFiltersModule.h"
#include "vtkTableAlgorithm.h"

class LANDSLIDEFILTERS_EXPORT vtkLandslideRunout : public vtkTableAlgorithm
{
public:
  static vtkLandslideRunout* New();
  vtkTypeMacro(vtkLandslideRunout, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Displacement (m) above which a particle belongs to the mobilised mass. Default 0.05.
  vtkSetClampMacro(MovingThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MovingThreshold, double);
  ///@}

  ///@{
  /// x of the original toe, used when UseToePosition is on; otherwise the toe is the initial front of the
  /// mobilised mass. Defaults: 0, off.
  vtkSetMacro(ToePosition, double);
  vtkGetMacro(ToePosition, double);
  vtkSetMacro(UseToePosition, vtkTypeBool);
  vtkGetMacro(UseToePosition, vtkTypeBool);
  vtkBooleanMacro(UseToePosition, vtkTypeBool);
  ///@}

protected:
  vtkLandslideRunout();
  ~vtkLandslideRunout() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MovingThreshold;
  double ToePosition;
  vtkTypeBool UseToePosition;

private:
  vtkLandslideRunout(const vtkLandslideRunout&) = delete;
  void operator=(const vtkLandslideRunout&) = delete;
};

#endif
