<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LandslidePlasticStrainField" class="vtkLandslidePlasticStrainField"
                 label="Landslide Plastic Strain Field">
      <Documentation short_help="SPH interpolation of the plastic fields onto a grid, masked outside the soil.">
        Interpolates plastic_strain, plastic_strain_rate and von_mises_plastic_strain of a particle cloud onto a
        regular grid with vtkSPHInterpolator (Wendland C2) and the particles' own smoothing length. Grid points
        outside the material (Shepard sum below the threshold) get NaN and inside_material = 0.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>Particles as written by landslide run (point arrays mass, density, plastic_*).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SampleDimensions" command="SetSampleDimensions" number_of_elements="3"
                         default_values="201 51 1">
        <Documentation>Grid points along x, y, z (z is 1 for plane strain).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing length h (m); 0 reads the field data smoothing_length_m.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShepardThreshold" command="SetShepardThreshold" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Grid points with a Shepard sum below this are outside the material.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Landslide"/></Hints>
    </SourceProxy>

    <SourceProxy name="LandslideSlipSurface" class="vtkLandslideSlipSurface" label="Landslide Slip Surface">
      <Documentation short_help="Slip surface along the band of highest plastic shear strain rate.">
        The mid-surface of the band of highest (smoothed) plastic shear strain rate, clipped to the soil and
        extended to the free surface at both ends (paper, Figure 5a), and the mobilised mass above it. Field
        data: found, max_depth_m, length_m, area_m2, mobilised_volume_m3. A stable slope gets no surface.
      </Documentation>
      <OutputPort name="SlipSurface" index="0"/>
      <OutputPort name="MobilisedMass" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>Particles with a plastic strain (rate) point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FieldName" command="SetFieldName" number_of_elements="1"
                            default_values="plastic_strain_rate">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array whose band marks the slip surface.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MinimumValue" command="SetMinimumValue" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>No slip surface when the smoothed field peaks below this (1/s for the rate).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BandFraction" command="SetBandFraction" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>The band: smoothed field at least this fraction of its peak.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfaceExclusion" command="SetSurfaceExclusion" number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Depth (particle spacings) below the free surface left out of the band (tension zone).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MidSurfaceWindow" command="SetMidSurfaceWindow" number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Spacings either side over which the band's mean offset is averaged along the surface (no lattice staircase).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing (m); 0 reads field data spacing_m.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingRadius" command="SetSmoothingRadius" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of the field smoothing (m); 0 uses the smoothing length.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Landslide"/></Hints>
    </SourceProxy>

    <SourceProxy name="LandslideDepositGeometry" class="vtkLandslideDepositGeometry"
                 label="Landslide Deposit Geometry">
      <Documentation short_help="Deposit profile, volume, thickness and centre-of-mass travel.">
        Free-surface profile of the particles at rest, with volume_m3, particle_volume_m3, max_thickness_m,
        length_m and the centre-of-mass travel as field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Documentation>Particles (SPH or DEM).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Base" command="SetBase" number_of_elements="1" default_values="0">
        <Documentation>Elevation the thickness and volume are measured from (m).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpeedThreshold" command="SetSpeedThreshold" number_of_elements="1"
                            default_values="1e+299">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particles faster than this (m/s) are not counted as deposit.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing (m); 0 reads field data spacing_m.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Landslide"/></Hints>
    </SourceProxy>

    <SourceProxy name="LandslideRunout" class="vtkLandslideRunout" label="Landslide Run-out">
      <Documentation short_help="Run-out distance, front position, travel angle, mass beyond the toe.">
        From the displacement array: the mobilised mass, its front, the run-out distance (toe advance), the
        travel angle (fall height over horizontal reach) and the fraction of mass beyond the toe, as a one-row
        table (use Plot Data Over Time for the front position over time).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Documentation>Particles with a displacement point array.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MovingThreshold" command="SetMovingThreshold" number_of_elements="1"
                            default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Displacement (m) above which a particle belongs to the mobilised mass.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseToePosition" command="SetUseToePosition" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Use ToePosition as the original toe (off: the initial front of the mobilised mass).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ToePosition" command="SetToePosition" number_of_elements="1" default_values="0">
        <Documentation>x of the original toe (m), used when UseToePosition is on.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Landslide"/></Hints>
    </SourceProxy>
    <SourceProxy name="LandslideDepositFront" class="vtkLandslideDepositFront" label="Landslide Deposit Front">
      <Documentation short_help="Front of a DEM deposit's continuous mass and a column collapse's run-out.">
        The solver's front rule on DEM grains: from the median grain forward in bins two grain sizes wide, the
        deposit ends before the first bin whose solid thickness is under max(d/4, MinThickness). Gives the
        front, the detached grains, the final height and, with InitialLength, (L - L0)/L0 as a one-row table;
        re-measures a finished run with another front thickness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Documentation>DEM grains (dem.pvd) with semi_axes, blockiness and orientation, or equivalent_diameter.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinThickness" command="SetMinThickness" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Thinnest deposit counted (m), where thicker than d/4 (the scene key runout.front_thickness).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InitialLength" command="SetInitialLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>A column collapse's initial length L0 (m), the column on x in [0, L0]; 0: no normalised run-out.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrainSize" command="SetGrainSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Grain size d (m); 0 reads the snapshot's grain_size_m, else the median equivalent diameter.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SliceThickness" command="SetSliceThickness" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>DEM slice thickness (m); 0 reads the snapshot's slice_thickness_m.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="Landslide"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
