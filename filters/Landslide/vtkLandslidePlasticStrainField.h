/**
 * @class vtkLandslidePlasticStrainField
 * @brief SPH interpolation of the plastic fields of a particle cloud onto a regular grid.
 *
 * Interpolates plastic_strain, plastic_strain_rate and von_mises_plastic_strain (and any other point
 * arrays) with vtkSPHInterpolator and the Wendland C2 kernel, using the particles' own smoothing length
 * (field data "smoothing_length_m" written by `landslide run`, or SmoothingLength). A volume mask marks
 * grid points outside the material (Shepard sum below ShepardThreshold): array "inside_material" is 0
 * there and the interpolated values are NaN, so empty space is never reported as zero strain.
 */
#ifndef vtkLandslidePlasticStrainField_h
#define vtkLandslidePlasticStrainField_h

#include "LandslideFiltersModule.h"
#include "vtkImageAlgorithm.h"

class LANDSLIDEFILTERS_EXPORT vtkLandslidePlasticStrainField : public vtkImageAlgorithm
{
public:
  static vtkLandslidePlasticStrainField* New();
  vtkTypeMacro(vtkLandslidePlasticStrainField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Grid points along x, y, z (z is 1 for a planar, plane-strain cloud). Default 201 x 51 x 1.
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  ///@}

  ///@{
  /// Smoothing length h (m); 0 reads the input's field data "smoothing_length_m". Default 0.
  vtkSetClampMacro(SmoothingLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingLength, double);
  ///@}

  ///@{
  /// Grid points whose Shepard sum is below this are outside the material. Default 0.5.
  vtkSetClampMacro(ShepardThreshold, double, 0.0, 1.0);
  vtkGetMacro(ShepardThreshold, double);
  ///@}

protected:
  vtkLandslidePlasticStrainField();
  ~vtkLandslidePlasticStrainField() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SampleDimensions[3];
  double SmoothingLength;
  double ShepardThreshold;

private:
  vtkLandslidePlasticStrainField(const vtkLandslidePlasticStrainField&) = delete;
  void operator=(const vtkLandslidePlasticStrainField&) = delete;
};

#endif
