/**
 * @class vtkLandslideDepositFront
 * @brief The front of a DEM deposit's continuous mass, its detached grains and, for a column collapse,
 * the normalised run-out (L - L0)/L0.
 *
 * Input: a DEM grain state as `landslide run` writes it (one point per grain with "semi_axes",
 * "blockiness" and "orientation" (w, x, y, z); or only "equivalent_diameter", read as spheres). The
 * front is core's coupling::depositFront, the rule the solver's summary and history use: from the
 * median grain forward in bins two GrainSize wide, the mass ends before the first bin whose solid
 * thickness is under max(GrainSize / 4, MinThickness). Re-measuring a finished run with another
 * MinThickness (runout.front_thickness) therefore needs no rerun.
 * Output: a one-row table (time_s, front_x_m, front_thickness_m, detached_particles, final_height_m,
 * normalised_runout), also as field data; normalised_runout is NaN unless InitialLength is set.
 */
#ifndef vtkLandslideDepositFront_h
#define vtkLandslideDepositFront_h

#include "LandslideFiltersModule.h"
#include "vtkTableAlgorithm.h"

class LANDSLIDEFILTERS_EXPORT vtkLandslideDepositFront : public vtkTableAlgorithm
{
public:
  static vtkLandslideDepositFront* New();
  vtkTypeMacro(vtkLandslideDepositFront, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Grain size d of the rule's bins (m); 0 reads field data "grain_size_m", else the median
  /// "equivalent_diameter". Default 0.
  vtkSetClampMacro(GrainSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(GrainSize, double);
  ///@}

  ///@{
  /// Thickness of the DEM slice (m) the bins' solid volume is spread over; 0 reads field data
  /// "slice_thickness_m". Default 0.
  vtkSetClampMacro(SliceThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SliceThickness, double);
  ///@}

  ///@{
  /// The thinnest deposit counted (m), where larger than GrainSize / 4 (runout.front_thickness).
  /// Default 0.
  vtkSetClampMacro(MinThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinThickness, double);
  ///@}

  ///@{
  /// A column collapse's initial length L0 (m), the column standing on x in [0, L0]; 0: no normalised
  /// run-out. Default 0.
  vtkSetClampMacro(InitialLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InitialLength, double);
  ///@}

protected:
  vtkLandslideDepositFront();
  ~vtkLandslideDepositFront() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double GrainSize;
  double SliceThickness;
  double MinThickness;
  double InitialLength;

private:
  vtkLandslideDepositFront(const vtkLandslideDepositFront&) = delete;
  void operator=(const vtkLandslideDepositFront&) = delete;
};

#endif
