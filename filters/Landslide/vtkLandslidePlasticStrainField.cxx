#include "vtkLandslidePlasticStrainField.h"

#include "LandslideParticleCloud.h"

#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSPHInterpolator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWendlandQuinticKernel.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkLandslidePlasticStrainField);

vtkLandslidePlasticStrainField::vtkLandslidePlasticStrainField()
  : SampleDimensions{ 201, 51, 1 }
  , SmoothingLength(0.0)
  , ShepardThreshold(0.5)
{
}

void vtkLandslidePlasticStrainField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDimensions: " << this->SampleDimensions[0] << " " << this->SampleDimensions[1] << " "
     << this->SampleDimensions[2] << "\n";
  os << indent << "SmoothingLength: " << this->SmoothingLength << "\n";
  os << indent << "ShepardThreshold: " << this->ShepardThreshold << "\n";
}

int vtkLandslidePlasticStrainField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLandslidePlasticStrainField::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The extent is fixed by SampleDimensions; origin and spacing follow the input in RequestData.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int ext[6] = { 0, std::max(1, this->SampleDimensions[0]) - 1, 0, std::max(1, this->SampleDimensions[1]) - 1, 0,
    std::max(1, this->SampleDimensions[2]) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext, 6);
  return 1;
}

int vtkLandslidePlasticStrainField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  landslide_filters::ParticleCloud cloud;
  if (!landslide_filters::ReadCloud(input, cloud))
  {
    vtkWarningMacro("no particles");
    return 1;
  }
  if (!input->GetPointData()->GetArray("mass") || !input->GetPointData()->GetArray("density"))
  {
    vtkErrorMacro("the input needs point arrays 'mass' and 'density' (as written by landslide run)");
    return 0;
  }
  const double h = this->SmoothingLength > 0.0 ? this->SmoothingLength
                                               : landslide_filters::FieldNumber(input, "smoothing_length_m", 0.0);
  if (!(h > 0.0))
  {
    vtkErrorMacro("no smoothing length: set SmoothingLength or give field data 'smoothing_length_m'");
    return 0;
  }
  double b[6];
  input->GetBounds(b);
  int dims[3] = { std::max(2, this->SampleDimensions[0]), std::max(2, this->SampleDimensions[1]),
    cloud.planar ? 1 : std::max(2, this->SampleDimensions[2]) };
  double origin[3], spacing[3];
  for (int d = 0; d < 3; ++d)
  {
    const double pad = (d == 2 && cloud.planar) ? 0.0 : h;
    origin[d] = b[2 * d] - pad;
    spacing[d] = dims[d] > 1 ? (b[2 * d + 1] - b[2 * d] + 2.0 * pad) / (dims[d] - 1) : 1.0;
  }
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(dims);
  grid->SetOrigin(origin);
  grid->SetSpacing(spacing);

  vtkNew<vtkWendlandQuinticKernel> kernel;  // Wendland C2: the solver's default kernel
  kernel->SetDimension(cloud.planar ? 2 : 3);
  kernel->SetSpatialStep(h);
  vtkNew<vtkSPHInterpolator> sph;
  sph->SetInputData(grid);
  sph->SetSourceData(input);
  sph->SetKernel(kernel);
  sph->SetMassArrayName("mass");
  sph->SetDensityArrayName("density");
  sph->ComputeShepardSumOn();
  sph->SetShepardSumArrayName("shepard_sum");
  sph->ShepardNormalizationOn();  // values are not biased low near the free surface
  sph->AddExcludedArray("id");  // integer labels are not fields to interpolate
  sph->AddExcludedArray("kind");
  sph->PassPointArraysOff();
  sph->PassFieldArraysOff();
  sph->Update();

  output->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  output->GetPointData()->ShallowCopy(vtkDataSet::SafeDownCast(sph->GetOutput())->GetPointData());

  // Volume mask: outside the material the values are not zero strain but unknown.
  vtkDataArray* shepard = output->GetPointData()->GetArray("shepard_sum");
  vtkNew<vtkUnsignedCharArray> inside;
  inside->SetName("inside_material");
  const vtkIdType n = output->GetNumberOfPoints();
  inside->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const bool in = shepard && shepard->GetTuple1(i) >= this->ShepardThreshold;
    inside->SetValue(i, in ? 1 : 0);
    if (in)
      continue;
    for (int a = 0; a < output->GetPointData()->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* arr = output->GetPointData()->GetArray(a);
      if (!arr || arr == shepard || (arr->GetDataType() != VTK_DOUBLE && arr->GetDataType() != VTK_FLOAT))
        continue;
      for (int c = 0; c < arr->GetNumberOfComponents(); ++c)
        arr->SetComponent(i, c, std::numeric_limits<double>::quiet_NaN());
    }
  }
  output->GetPointData()->AddArray(inside);
  output->GetPointData()->SetActiveScalars("plastic_strain");
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  landslide_filters::SetFieldNumber(output->GetFieldData(), "interpolation_smoothing_length_m", h);
  return 1;
}
