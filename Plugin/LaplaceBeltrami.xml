<ServerManagerConfiguration>
  <!-- Array selections (SetInputArrayToProcess: index, port, connection, association, name) start
       at None in pvpython and in the GUI, whatever arrays the input (or the active source) has:
       their five default values are split by default_values_delimiter (without one, ParaView keeps
       the whole string as the index and leaves the association and the name empty, which pvpython
       fills with the input's active array whenever Input is set), and the NoDefault hint keeps
       the proxy's initialisation from replacing None by the input's active array (or, for a list
       such as TransferArrays, by all its arrays). -->
  <!-- Properties shared by several filters, inherited through base_proxygroup/base_proxyname. -->
  <ProxyGroup name="laplacebeltrami_base">
    <SourceProxy name="CellSettings" class="vtkLaplaceBeltramiAlgorithm">
      <Documentation>
        Not a filter: the input and the neighbourhood and cell settings (vtkLaplaceBeltramiAlgorithm)
        that the filters building local tangent-plane cells inherit.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
          <DataType value="vtkImageData"/>
          <DataType value="vtkRectilinearGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
        <Documentation>Any point set: a point cloud, a mesh or a grid. Its points are used, and its Normals and AreaElement arrays when present.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
                         number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Number k of nearest neighbours for the normals, the local point spacing and the minimum neighbourhood of a cell, 3-1000. -1 (default, FromInput): the k the input's arrays were made with (field data NumberOfNeighbors), so that a k chosen upstream flows down the pipeline, and 20 when the input records none. A k other than the recorded one recomputes the input's AreaElement and eigenvectors, with a warning.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AreaMethod" command="SetAreaMethod"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="FromInput"/>
          <Entry value="0" text="AVD"/>
          <Entry value="1" text="PBMH"/>
          <Entry value="2" text="BSW"/>
          <Entry value="3" text="Geodesic"/>
          <Entry value="4" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>The area element. FromInput (default): the method the input's area elements were recorded with (field data AreaMethod), so that a method chosen upstream flows down the pipeline, and Adaptive when the input records none. AVD (Qin et al.): Voronoi cell of the neighbours placed at the symmetric distance (|proj_Tp(q-p)| + |proj_Tq(q-p)|)/2 along their projection. PBMH (Liu et al. 2012): Voronoi cell of the plain orthogonal projections. BSW (Belkin et al. 2009): a third of the local Delaunay star of the projections. Geodesic: neighbours placed along their projection at the chord |q-p|, which falls short of the geodesic three times less than the projections on curved surfaces (most accurate on real scans and creases; see README). Adaptive: the chord where a neighbour's offset across the surface is geometry, and the projection corrected for the noise the fitted plane keeps where it is noise (quadric fits at 12 and 20 neighbours tell the two apart), so that noisy scans are not inflated as by the chord; right on clean, noisy, thin and creased clouds alike, hence the default.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius"
                            number_of_elements="1" default_values="-1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Bound delta of a cell, in coordinate units. 0 selects RadiusFactor times the local point spacing. -1 (default, FromInput): the Radius the input's area elements were made with (field data Radius), and 0 when the input records none. A Radius other than the recorded one recomputes the input's AreaElement and eigenvectors, with a warning.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" command="SetRadiusFactor"
                            number_of_elements="1" default_values="-1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="20"/>
        <Documentation>delta in multiples of the local point spacing when Radius is 0, range 1-20. -1 (default, FromInput): the RadiusFactor the input's area elements were made with (field data RadiusFactor), and 3 when the input records none. A RadiusFactor other than the recorded one recomputes the input's AreaElement and eigenvectors, with a warning.</Documentation>
      </DoubleVectorProperty>
      <!-- Panel sections; groups refer to properties by name and are copied into the filters. -->
      <PropertyGroup label="Neighbourhood">
        <Property name="NumberOfNeighbors"/>
      </PropertyGroup>
      <PropertyGroup label="Cells">
        <Property name="AreaMethod"/>
        <Property name="Radius"/>
        <Property name="RadiusFactor"/>
      </PropertyGroup>
    </SourceProxy>

    <SourceProxy name="OperatorSettings" class="vtkLaplaceBeltramiOperatorAlgorithm"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="CellSettings">
      <Documentation>
        Not a filter: CellSettings plus the choice of discretisation and its settings
        (vtkLaplaceBeltramiOperatorAlgorithm), inherited by the filters that assemble the operator.
      </Documentation>
      <IntVectorProperty name="OperatorType" command="SetOperatorType"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="FromInput"/>
          <Entry value="0" text="HeatKernel"/>
          <Entry value="1" text="FiniteVolume"/>
        </EnumerationDomain>
        <Documentation>The discretisation. FromInput (default): the type the input's arrays were recorded with (field data OperatorType), and FiniteVolume when the input records none. FiniteVolume: fluxes through the edges of the local cells, about 7 entries per row and the most accurate. HeatKernel: the paper's Gaussian-kernel operator (Eq. 5), about 110 entries per row.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KernelWidth" command="SetKernelWidth"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>HeatKernel only: kernel width t in squared coordinate units, the same for every point. 0 (default) selects KernelWidthFactor times the squared point spacing: per point with AdaptiveKernelWidth, else the median one.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelWidthFactor" command="SetKernelWidthFactor"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>HeatKernel only: t in multiples of the squared median spacing when KernelWidth is 0. Default 1, range 0.1-100.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelSupport" command="SetKernelSupport"
                            number_of_elements="1" default_values="9"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="50"/>
        <Documentation>HeatKernel only: pairs farther apart than sqrt(4 t KernelSupport) get no weight. Default 9, range 1-50.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdaptiveKernelWidth" command="SetAdaptiveKernelWidth"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>HeatKernel only, when KernelWidth is 0: every point gets its own kernel width from its local spacing (smoothed over the kernel radius; a pair takes the harmonic mean), so that clouds of varying density are neither over-smoothed where dense nor under-sampled where sparse. 8000-point sphere with ten-to-one density, eigenvalues l = 1..5: 2.3 % mean error instead of 7 %. Off gives the paper's single t.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalizeKernel" command="SetNormalizeKernel"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>HeatKernel only: the kernel constant per point from the samples, so that every row is exact on quadratic functions (within 15 % of the analytic constant, which boundaries keep). Removes the 2 % low bias of the eigenvalues on random clouds. Off gives the paper's analytic constant.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CreaseAwareDistance" command="SetCreaseAwareDistance"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>HeatKernel only: pair distances along a two-segment path through the surface near the midpoint (using the normals) instead of the straight line, which cuts sharp creases. Lowers the Delta f error along a 30-120 degree fold 2-9 times; slightly less accurate on smooth or noisy surfaces, hence off by default.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Operator">
        <Property name="OperatorType"/>
      </PropertyGroup>
      <!-- Shown only while OperatorType is HeatKernel (value 0). -->
      <PropertyGroup label="Heat kernel">
        <Property name="KernelWidth"/>
        <Property name="KernelWidthFactor"/>
        <Property name="KernelSupport"/>
        <Property name="AdaptiveKernelWidth"/>
        <Property name="NormalizeKernel"/>
        <Property name="CreaseAwareDistance"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OperatorType" value="0"/>
        </Hints>
      </PropertyGroup>
    </SourceProxy>

    <SourceProxy name="SpectrumSettings" class="vtkLaplaceBeltramiSpectralAlgorithm"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="OperatorSettings">
      <Documentation>
        Not a filter: OperatorSettings plus the settings of the eigensolve, inherited by the
        filters that compute eigenpairs (Eigenvectors, Reconstruction, SpectralFilter,
        Signatures).
      </Documentation>
      <IntVectorProperty name="BoundaryCondition" command="SetBoundaryCondition"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Neumann"/>
          <Entry value="1" text="Dirichlet"/>
        </EnumerationDomain>
        <Documentation>The boundary condition of the eigenproblem on an open surface, for both operators. Neumann (default): no flux across the boundary, the operator as assembled; every connected component has a zero eigenvalue (its constant mode). Dirichlet: the eigenvectors are 0 on the BoundaryPoints (their rows and columns are removed before the eigensolve), and a component with boundary points has no zero eigenvalue; a closed component keeps its zero, with a warning. Recorded in the output's field data: an input eigenbasis of the other condition is not reused. Reconstruction refuses Dirichlet (it cannot rebuild the boundary's positions), as does the distributed (MPI) eigensolve.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PairsPerSlice" command="SetPairsPerSlice"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Spectrum slicing of the block eigensolver: the eigenpairs computed around each shift. 0 (default) chooses automatically: one shift up to 500 pairs beyond the constant modes, slices of 250 above. A positive value slices whenever more pairs than it are wanted. Each slice factorizes the shifted operator once (its inertia proves that no pair is missed or doubled at a slice edge) and holds a basis of about 3 PairsPerSlice + 150 vectors: smaller slices need less memory and more factorizations. The eigenvalues do not depend on it beyond the convergence tolerance. Range 0-10000.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Operator">
        <Property name="BoundaryCondition"/>
      </PropertyGroup>
      <PropertyGroup label="Eigensolver">
        <Property name="PairsPerSlice"/>
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiNormals"
                 class="vtkLaplaceBeltramiNormals"
                 label="Laplace-Beltrami Normals">
      <Documentation
        long_help="Unit normals of a raw point cloud: PCA, a robust refinement at creases and outliers, consistent orientation."
        short_help="Robust normals of a point cloud.">
        Estimates a unit normal at every point by PCA over its NumberOfNeighbors nearest
        neighbours, optionally refines it by an iteratively reweighted plane fit that
        down-weights neighbours across creases and outliers (RobustIterations), and orients all
        normals consistently along the neighbour graph (outwards on closed surfaces). Adds the point array Normals (also the
        active normals); all input arrays and cells pass through.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
          <DataType value="vtkImageData"/>
          <DataType value="vtkRectilinearGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="sensor_array" attribute_type="point" number_of_components="3" optional="1"/>
        <Documentation>Any point set: a point cloud, a mesh or a grid; only its points are used (its Normals for the sign or with KeepInputNormals, and the SensorArray for the Viewpoint orientation).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
                         number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Number k of nearest neighbours of each fit, 3-1000. -1 (default, FromInput): the k recorded in the input's field data (NumberOfNeighbors) by a filter upstream, and 20 when none is recorded.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Orientation" command="SetOrientation"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Consistent"/>
          <Entry value="1" text="Centroid"/>
          <Entry value="2" text="None"/>
          <Entry value="3" text="Viewpoint"/>
        </EnumerationDomain>
        <Documentation>How the sign is chosen. Consistent (default): neighbours agree, propagated along a spanning tree of the neighbour graph from the highest point (outwards on closed surfaces); when the input has valid Normals and KeepInputNormals is off, each estimated normal takes the sign of the input's instead. Centroid: away from the cloud's centroid. None: as the eigensolver gives. Viewpoint: towards the sensor that saw each point (the SensorArray per point, or the Viewpoint position), by a vote of the point's neighbours weighted by how face-on they are seen, so that points seen at grazing angles follow them. Viewpoint is not distributed yet: in an MPI run the pieces orient Consistent, with a warning.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Viewpoint" command="SetViewpoint"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>The sensor position (input coordinates) of the Viewpoint orientation, used when no SensorArray is selected. Default (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SensorArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" input_domain_name="sensor_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>For the Viewpoint orientation: a 3-component point array with the position of the sensor that saw each point (scanner data carries it). None (default): the Viewpoint position for every point.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="KeepInputNormals" command="SetKeepInputNormals"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Pass valid input Normals through instead of estimating them. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RobustIterations" command="SetRobustIterations"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Iterations of the robust refinement after PCA (try 20): down-weights neighbours across creases and outliers, which gives better normals next to creases. 0 (default) gives plain PCA, whose bisecting normals at a crease suit the area elements better. Range 0-100.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RobustScale" command="SetRobustScale"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="10"/>
        <Documentation>Width of the robust weights in local point spacings. Default 0.5, range 0.05-10; larger tolerates more noise, smaller separates creases better.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami" icon=":/LaplaceBeltrami/Icons/Normals.svg"/>
        <PipelineIcon name=":/LaplaceBeltrami/Icons/Normals.svg" port="0"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiAreaElements"
                 class="vtkLaplaceBeltramiAreaElements"
                 label="Laplace-Beltrami Area Elements"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="CellSettings">
      <Documentation
        long_help="Area element of every point from its anisotropic Voronoi cell in the tangent plane."
        short_help="Area elements of a point cloud.">
        Computes the area element of every point as in Qin et al. (anisotropic Voronoi diagram):
        the neighbours of p are placed in the tangent plane of p (by default at the Adaptive
        distance, the chord where the offset across the surface is geometry; with AreaMethod AVD
        at the paper's symmetric distance (|proj_Tp(q-p)| + |proj_Tq(q-p)|)/2), and the area of
        the Voronoi cell of p among them, bounded by the delta-disk and at boundary points by the
        hull of the neighbours, is the area element (AreaMethod PBMH uses the plain projections). Uses the input Normals when
        present, else estimates them (PCA) and adds them. Adds the point arrays AreaElement (its
        sum is the surface area) and BoundaryPoints (1 on the boundary), and the field data
        AreaMethod.
      </Documentation>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami" icon=":/LaplaceBeltrami/Icons/AreaElements.svg"/>
        <PipelineIcon name=":/LaplaceBeltrami/Icons/AreaElements.svg" port="0"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiEigenvectors"
                 class="vtkLaplaceBeltramiEigenvectors"
                 label="Laplace-Beltrami Eigenvectors"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="SpectrumSettings">
      <Documentation
        long_help="The smallest eigenpairs of the Laplace-Beltrami operator of a point cloud."
        short_help="Laplace-Beltrami eigenvectors of a point cloud.">
        Assembles the Laplace-Beltrami operator (finite volume on the local anisotropic Voronoi cells by default,
        or the paper's heat kernel) in the symmetric form S h = lambda A h and computes its
        NumberOfEigenpairs smallest eigenpairs (shift-invert Lanczos). Adds the point arrays
        Eigenvector_000, Eigenvector_001, ... (A-orthonormal, ascending eigenvalue, 000 is the
        constant mode under BoundaryCondition Neumann; under Dirichlet all are 0 on the
        BoundaryPoints) and the field data Eigenvalues; the second output is a table of Index and
        Eigenvalue for plotting the spectrum. Uses the input AreaElement and Normals when
        present, else computes and adds them.
      </Documentation>
      <OutputPort name="Output" index="0"/>
      <OutputPort name="Spectrum" index="1"/>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>How many of the smallest eigenpairs to compute, the constant mode included. Default 20, range 1-10000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Eigensolver" command="SetEigensolver"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Block"/>
          <Entry value="1" text="Spectra"/>
        </EnumerationDomain>
        <Documentation>Which iterative eigensolver runs (small clouds are solved densely either way). Block (default): block Krylov-Schur with 8 right-hand sides per solve of the Cholesky factor, locking and exact deflation of the constant mode of every connected component, about 0.3-0.5 times the time of Spectra at 36-100 eigenpairs. Spectra: Spectra's Lanczos solver, one right-hand side per solve, the previous default. Both give the same eigenvalues to the convergence tolerance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EigenvectorPrecision" command="SetEigenvectorPrecision"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Double"/>
          <Entry value="1" text="Float"/>
        </EnumerationDomain>
        <Documentation>The type of the Eigenvector_NNN arrays. Double (default): the solver's values. Float: each value rounded once to 32 bits (relative error at most 2^-24), half the memory, for thousands of eigenpairs. The eigensolve runs in double either way, so the eigenvalues do not change. Recorded in the field data (EigenvectorPrecision); Reconstruction, Spectral Filter and Signatures accept either type as input.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami" icon=":/LaplaceBeltrami/Icons/Eigenvectors.svg"/>
        <PipelineIcon name=":/LaplaceBeltrami/Icons/Eigenvectors.svg" port="0"/>
        <!-- On Apply, the GUI shows port 1 in a new line chart, with the representation below. -->
        <View type="XYChartView" port="1"/>
        <Representation view="XYChartView" port="1" type="LaplaceBeltramiSpectrumRepresentation"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiOperator"
                 class="vtkLaplaceBeltramiOperator"
                 label="Laplace-Beltrami Operator"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="OperatorSettings">
      <Documentation
        long_help="Applies the Laplace-Beltrami operator to a point array, and to the coordinates for the mean curvature."
        short_help="Laplace-Beltrami of a point array; mean curvature.">
        Computes Delta f for the selected point array (each component on its own) and adds
        NAME_Laplacian. With ComputeMeanCurvature on it also applies the operator to the
        coordinates (Delta x = -2 H n) and adds MeanCurvatureNormal (-Delta x / 2) and
        MeanCurvature (signed by the normals). With the finite-volume operator the result is
        averaged once with a narrow Gaussian (Smoothing), which makes the pointwise values
        converge on irregular clouds.
      </Documentation>
      <StringVectorProperty name="SelectInputArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to apply the operator to (any number of components), or None (default) for the mean curvature alone.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeMeanCurvature" command="SetComputeMeanCurvature"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also apply the operator to the coordinates and add MeanCurvature and MeanCurvatureNormal. Default on. The field data MeanCurvatureColorRange holds [-m, m], m the 98th percentile of |MeanCurvature| over the points with area: the output is first coloured on that range, so that a few extreme points of a scan (rims, noise) do not leave the rest white; Rescale to Data Range shows the full range.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smoothing" command="SetSmoothing"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>FiniteVolume only: average the result once with a Gaussian of width SmoothingWidthFactor times the squared median spacing, which makes pointwise values convergent. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWidthFactor" command="SetSmoothingWidthFactor"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="10"/>
        <Documentation>Smoothing width in multiples of the squared median spacing. Default 1, range 0.1-10.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExportOperator" command="SetExportOperator"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also add the stiffness matrix S (symmetric; -Delta = A^-1 S) in compressed-row form as field data StiffnessRowOffsets, StiffnessColumns, StiffnessValues, e.g. for scipy.sparse.csr_matrix, and per row the input point it stands for (StiffnessPointIds) and its mass (StiffnessMass: A = diag(StiffnessMass); the rows are the distinct points, so with coincident points fewer rows than points; StiffnessFirstRow and StiffnessGlobalRows place them in the whole S: on a distributed cloud each rank exports its own rows, in global numbering). Default off.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami" icon=":/LaplaceBeltrami/Icons/Operator.svg"/>
        <PipelineIcon name=":/LaplaceBeltrami/Icons/Operator.svg" port="0"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiReconstruction"
                 class="vtkLaplaceBeltramiReconstruction"
                 label="Laplace-Beltrami Reconstruction"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="SpectrumSettings">
      <Documentation
        long_help="Spectral reconstruction of the points (and optionally a point array) from the first eigenvectors."
        short_help="Spectral reconstruction of a point cloud.">
        Replaces the points by their A-orthogonal projection on the first NumberOfBases
        eigenvectors of the Laplace-Beltrami operator (Qin et al., Eq. 18): few bases keep the
        coarse shape, all bases reproduce the input. Uses the input's Eigenvector_000... and
        AreaElement arrays when it has enough of them, else computes them. Adds
        ReconstructionError (distance to the input point) and, for a selected array,
        NAME_Reconstruction.
      </Documentation>
      <IntVectorProperty name="NumberOfBases" command="SetNumberOfBases"
                         number_of_elements="1" default_values="50">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>How many eigenvectors, the constant mode included, span the reconstruction. Default 50, range 1-10000.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SelectInputArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A point array to reconstruct as well, or None (default).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami" icon=":/LaplaceBeltrami/Icons/Reconstruction.svg"/>
        <PipelineIcon name=":/LaplaceBeltrami/Icons/Reconstruction.svg" port="0"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <!-- The applications of the operator (spectral filtering, shape signatures, geodesic distance),
       in a filters group of their own. -->
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiSpectralFilter"
                 class="vtkLaplaceBeltramiSpectralFilter"
                 label="Laplace-Beltrami Spectral Filter"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="SpectrumSettings">
      <Documentation
        long_help="Low-pass, band gain or heat diffusion of the points (and optionally a point array) through the Laplace-Beltrami eigenbasis."
        short_help="Spectral filtering of a point cloud.">
        Rebuilds the points from the first NumberOfBases eigenvectors with a transfer function
        T of the eigenvalue: LowPass (smooth cutoff, denoising), BandGain (a band of scales
        scaled by Gain: feature enhancement or exaggeration) or Heat (diffusion exp(-Time lambda)).
        Method Implicit computes the heat flow without eigenpairs by sparse solves
        (A + Time/ImplicitSteps S) x' = A x, for large clouds. Uses the input's Eigenvector_...,
        AreaElement and field data Eigenvalues when present. Adds Displacement (filtered minus
        input point) and, for a selected array, NAME_Filtered; field data TransferFunction and
        FilterEigenvalues (or HeatTime).
      </Documentation>
      <IntVectorProperty name="Method" command="SetMethod"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spectral"/>
          <Entry value="1" text="Implicit"/>
        </EnumerationDomain>
        <Documentation>Spectral (default): the transfer applied to the eigenbasis coefficients. Implicit: the heat flow by ImplicitSteps sparse Cholesky solves, no eigenpairs (Transfer Heat only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Transfer" command="SetTransfer"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LowPass"/>
          <Entry value="1" text="BandGain"/>
          <Entry value="2" text="Heat"/>
        </EnumerationDomain>
        <Documentation>The transfer function of the eigenvalue. LowPass (default): 1 below Cutoff (1 - TaperWidth), 0 above Cutoff (1 + TaperWidth), a raised cosine between. BandGain: Gain on [BandLow, BandHigh] with smooth edges, 1 elsewhere (also beyond the basis). Heat: exp(-Time lambda).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfBases" command="SetNumberOfBases"
                         number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Spectral method: how many eigenvectors, the constant mode included, form the basis. Default 100, range 1-10000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Cutoff" command="SetCutoff"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>LowPass: the eigenvalue where the transfer is 1/2 (squared inverse length). 0 (default) selects the last basis eigenvalue divided by 1 + TaperWidth, so the taper ends at the last basis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TaperWidth" command="SetTaperWidth"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="0.95"/>
        <Documentation>Relative half-width w of every smooth edge: an edge at lambda0 runs from lambda0 (1 - w) to lambda0 (1 + w). Default 0.5, range 0 (hard cut, rings) to 0.95.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BandLow" command="SetBandLow"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>BandGain: the lower eigenvalue of the band. 0 (default) selects the fifth eigenvalue divided by 1 + TaperWidth (full gain from the first mode after the constant and the three lowest ones).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BandHigh" command="SetBandHigh"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>BandGain: the upper eigenvalue of the band. 0 (default) selects the last basis eigenvalue divided by 1 + TaperWidth.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gain" command="SetGain"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>BandGain: the gain of the band. Default 2, range 0-100 (above 1 enhances, below 1 attenuates).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Time" command="SetTime"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Heat: the diffusion time in squared coordinate units. 0 (default) selects 10 h^2, h the median point spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImplicitSteps" command="SetImplicitSteps"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Implicit method: backward-Euler steps of the heat flow (one factorization for all). Default 1, range 1-1000; the transfer is (1 + Time lambda / steps)^-steps.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SelectInputArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" input_domain_name="input_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A point array to filter as well (any number of components), or None (default).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiSignatures"
                 class="vtkLaplaceBeltramiSignatures"
                 label="Laplace-Beltrami Signatures"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="SpectrumSettings">
      <Documentation
        long_help="Heat kernel, wave kernel and global point signatures of every point, from the Laplace-Beltrami eigenpairs."
        short_help="Spectral shape signatures of a point cloud.">
        Adds HeatKernelSignature (sum_k exp(-lambda_k t) h_k^2 at NumberOfTimes log-spaced times),
        WaveKernelSignature (NumberOfEnergies log-normal band filters of the spectrum) and
        GlobalPointSignature (h_k / sqrt(lambda_k)) as multi-component point arrays, and the
        times and energies as field data (HeatKernelTimes, WaveKernelEnergies, WaveKernelSigma).
        Uses the input's Eigenvector_..., AreaElement and field data Eigenvalues when present.
        Scaling the cloud by s scales HKS and WKS by 1/s^2 (times by s^2) and leaves GPS.
      </Documentation>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
                         number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="10000"/>
        <Documentation>How many eigenpairs, the constant mode included, the signatures sum. Default 100, range 2-10000; small heat times need many.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfTimes" command="SetNumberOfTimes"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The number of heat kernel times (components of HeatKernelSignature), log-spaced from MinimumTime to MaximumTime. Default 16, range 1-1000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumTime" command="SetMinimumTime"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The smallest heat time (squared coordinate units). 0 (default) selects 4 ln 10 / largest eigenvalue.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTime" command="SetMaximumTime"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The largest heat time. 0 (default) selects 4 ln 10 / smallest non-zero eigenvalue.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfEnergies" command="SetNumberOfEnergies"
                         number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The number of wave kernel energies (components of WaveKernelSignature), with sigma = 7 (ln lambda_max - ln lambda_1) / NumberOfEnergies (Aubry et al.). Default 100, range 1-1000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfGPSComponents" command="SetNumberOfGPSComponents"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>The number of components of GlobalPointSignature (at most the non-constant eigenpairs). Default 20, range 1-10000.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiCorrespondence"
                 class="vtkLaplaceBeltramiCorrespondence"
                 label="Laplace-Beltrami Correspondence"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="SpectrumSettings">
      <Documentation
        long_help="Which target point corresponds to each source point, through a functional map between the Laplace-Beltrami eigenbases of two point sets."
        short_help="Point-to-point correspondence between two point clouds.">
        Input (port 0) is the source, Target (port 1) the target: two scans of one object (poses,
        sessions, resolutions, units) or two specimens of one kind. Each one's eigenbasis is taken
        from its Eigenvector_..., AreaElement and Eigenvalues when present, else computed. Both
        are normalised to unit area; a functional map of NumberOfBasesStart bases is fitted to the
        wave kernel signatures (with commutativity and orthogonality), refined by ZoomOut up to
        NumberOfBasesEnd on farthest-point subsamples, and every source point is mapped to the
        target point nearest in the spectral embedding. Adds CorrespondingPointId,
        CorrespondencePosition, the transferred arrays (name_Transferred) and the field data
        FunctionalMap. On a symmetric shape it warns that landmarks are needed.
      </Documentation>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
          <DataType value="vtkImageData"/>
          <DataType value="vtkRectilinearGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="target_array" attribute_type="point" optional="1"/>
        <Documentation>The target point set, whose points the source's points are mapped to and whose selected arrays are carried over.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfBasesStart" command="SetNumberOfBasesStart"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>The size of the first functional map, fitted to the descriptors. Default 20 (the low modes of a scan are stable and well separated), range 2-1000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfBasesEnd" command="SetNumberOfBasesEnd"
                         number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>The size of the final map after ZoomOut, and the eigenpairs each input needs. Default 100, range 2-1000; at least NumberOfBasesStart. More bases resolve finer detail and cost more time.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ZoomOutStep" command="SetZoomOutStep"
                         number_of_elements="1" default_values="5"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The bases added per ZoomOut step. Default 5, range 1-1000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubsampleSize" command="SetSubsampleSize"
                         number_of_elements="1" default_values="3000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000000"/>
        <Documentation>The points of each cloud's farthest-point subsample on which ZoomOut runs (the final map covers every point). Default 3000; 0 uses all points. Range 0-10000000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Descriptors" command="SetDescriptors"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Wave"/>
          <Entry value="1" text="Heat"/>
          <Entry value="2" text="WaveAndHeat"/>
        </EnumerationDomain>
        <Documentation>The descriptors of the first map: Wave (wave kernel signature, default: it weighs the scales of the spectrum evenly), Heat (heat kernel signature) or both.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDescriptors" command="SetNumberOfDescriptors"
                         number_of_elements="1" default_values="100"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>The number of wave kernel energies (and heat kernel times). Default 100 (Aubry et al.), range 1-1000.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TransferArrays" command="AddTransferArray"
                            clean_command="RemoveAllTransferArrays"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <ArrayListDomain name="array_list" input_domain_name="target_array">
          <RequiredProperties>
            <Property name="Target" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Target point arrays carried to the source as name_Transferred (the value at the corresponding target point). None by default, whatever arrays the target has.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IdTypeVectorProperty name="LandmarkPairs" command="AddLandmarkPair"
                            clean_command="RemoveAllLandmarkPairs"
                            repeat_command="1" number_of_elements_per_command="2"
                            number_of_elements="0" default_values="">
        <Documentation>Optional pairs (source point id, target point id) known to correspond. Give three or more, away from the symmetry planes, when the filter warns that the shapes are symmetric.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiGeodesicDistance"
                 class="vtkLaplaceBeltramiGeodesicDistance"
                 label="Laplace-Beltrami Geodesic Distance"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="OperatorSettings">
      <Documentation
        long_help="Geodesic distance from source points by the heat method on the Laplace-Beltrami operator."
        short_help="Geodesic distance on a point cloud.">
        Adds GeodesicDistance: the distance along the surface to the nearest source point, by
        the heat method of Crane, Weischedel and Wardetzky (2013): one heat solve
        (A + t S) u = sources, the normalised gradient field, one Poisson solve, with gradient
        and divergence on the operator's own couplings. The sources are the points where
        SourceArray is nonzero (a selection turned into an array works too). The
        factorizations are kept, so changing only the sources costs two solves.
      </Documentation>
      <StringVectorProperty name="SourceArray" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;0;None">
        <ArrayListDomain name="array_list" input_domain_name="input_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array that is nonzero at the source points (any component). It starts at None, whatever arrays the input has: choose it before applying.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimeFactor" command="SetTimeFactor"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>The heat time t in multiples of the squared median point spacing. Default 1 (t = h^2, Crane et al.), range 0.1-100; larger values smooth the distance near the sources and on noisy clouds.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiSkeleton"
                 class="vtkLaplaceBeltramiSkeleton"
                 label="Laplace-Beltrami Skeleton"
                 base_proxygroup="laplacebeltrami_base" base_proxyname="OperatorSettings">
      <Documentation
        long_help="The curve skeleton of a point cloud by Laplacian contraction on the Laplace-Beltrami operator."
        short_help="Curve skeleton of a point cloud.">
        Contracts the cloud by iterated implicit least-squares steps
        (W_L^2 S^T S + W_H^2) X' = W_H^2 X on the operator's stiffness S, the contraction weight
        W_L growing per step and the attraction weights W_H following the shrink of each point's
        neighbourhood (Cao et al. 2010); a point whose neighbourhood has become thin (its width
        under a tenth of its length: it lies on a curve) has its W_H grow with W_L from then on,
        so parts that collapse early (thin limbs, ears) are not shortened while the thick parts
        still contract. The rule is scale-free (a ratio of lengths), so the defaults suit raw
        scans at any scale and density. The contraction stops when the area ratio falls below
        AreaRatio, when a step shrinks it by less than 5 % (converged) or when the shrinking
        stalls; then covers the contracted points with balls, joins the nodes whose
        clusters are adjacent on the input surface and collapses triangles and short loops, so
        that the graph is a curve. Output 0 is the input with the point arrays ContractedPoints
        and SkeletonNode; output 1 is the skeleton as lines, with NodeDegree, NumberOfPoints and
        the field data NumberOfLoops, NumberOfBranches and NumberOfJunctions.
      </Documentation>
      <OutputPort name="Output" index="0"/>
      <OutputPort name="Skeleton" index="1"/>
      <DoubleVectorProperty name="ContractionWeight" command="SetContractionWeight"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0.001" max="100"/>
        <Documentation>The initial contraction weight W_L0 in units of D / sqrt(mean AreaElement), D the bounding-box diagonal. Default 0.2 (Cao et al.'s 1 / (5 sqrt(mean area)) on a cloud of unit size), range 0.001-100; larger values contract faster and coarser.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContractionGrowth" command="SetContractionGrowth"
                            number_of_elements="1" default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.1" max="10"/>
        <Documentation>The factor by which the contraction weight grows per step. Default 3, range 1.1-10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AttractionWeight" command="SetAttractionWeight"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>The initial attraction weight W_H0, against W_L0. Default 1, range 0.01-100; larger values hold the points nearer their positions.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaRatio" command="SetAreaRatio"
                            number_of_elements="1" default_values="0.01"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06" max="0.5"/>
        <Documentation>The contraction stops when the area ratio (the area-weighted mean shrink of the points' neighbourhoods) falls below this. Default 0.01, range 1e-6 - 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>The most contraction steps. Default 20, range 1-100.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SampleRadiusFactor" command="SetSampleRadiusFactor"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.5" max="100"/>
        <Documentation>The radius of the balls that sample the contracted points into skeleton nodes, in multiples of the median point spacing. Default 3, range 0.5-100; larger values give fewer, farther nodes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LoopLength" command="SetLoopLength"
                            number_of_elements="1" default_values="8">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Cycles of the node graph shorter than LoopLength sample radii are collapsed (0 keeps every cycle that is not a triangle). Default 8, range 0-1000; a true loop of the shape must be longer.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
