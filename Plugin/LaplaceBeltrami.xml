<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiNormals"
                 class="vtkLaplaceBeltramiNormals"
                 label="Laplace-Beltrami Normals">
      <Documentation
        long_help="Unit normals of a raw point cloud by PCA over the k nearest neighbours."
        short_help="PCA normals of a point cloud.">
        Estimates a unit normal at every point as the direction of least variance of the point
        and its NumberOfNeighbors nearest neighbours (principal component analysis), oriented
        away from the centroid of the cloud. Adds the point array Normals (also the active
        normals); all input arrays and cells pass through.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>Any point set: a point cloud, a mesh or a grid; only its points are used.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Number k of nearest neighbours in each PCA. Default 20, range 3-1000.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiAreaElements"
                 class="vtkLaplaceBeltramiAreaElements"
                 label="Laplace-Beltrami Area Elements">
      <Documentation
        long_help="Area element of every point from the anisotropic Voronoi diagram (AVD) in its tangent plane."
        short_help="AVD area elements of a point cloud.">
        Computes the area element of every point as in Qin et al. (anisotropic Voronoi diagram):
        the neighbours of p (its delta-ball and its k nearest neighbours) are placed in the
        tangent plane of p at the symmetric distance (|proj_Tp(q-p)| + |proj_Tq(q-p)|)/2, and the
        area of the Voronoi cell of p among them, bounded by the delta-disk, is the area
        element. Uses the input Normals when present, else estimates them (PCA) and adds them.
        Adds the point array AreaElement; its sum is the surface area.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>Any point set; its points, and its Normals array when present, are used.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Number k of nearest neighbours that always take part in a cell (and in the normals when they are estimated). Default 20, range 3-1000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Neighbourhood radius delta in coordinate units. 0 (default) selects RadiusFactor times the local point spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" command="SetRadiusFactor"
                            number_of_elements="1" default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="20"/>
        <Documentation>delta in multiples of the local point spacing when Radius is 0. Default 3, range 1-20.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="LaplaceBeltramiEigenvectors"
                 class="vtkLaplaceBeltramiEigenvectors"
                 label="Laplace-Beltrami Eigenvectors">
      <Documentation
        long_help="The smallest eigenpairs of the heat-kernel Laplace-Beltrami operator of a point cloud."
        short_help="Laplace-Beltrami eigenvectors of a point cloud.">
        Assembles the heat-kernel Laplace-Beltrami operator (Qin et al., Eq. 5) with AVD area
        elements in the symmetric form S h = lambda A h and computes its NumberOfEigenpairs
        smallest eigenpairs (shift-invert Lanczos). Adds the point arrays Eigenvector_000,
        Eigenvector_001, ... (A-orthonormal, ascending eigenvalue, 000 is the constant mode) and
        the field data Eigenvalues; the second output is a table of Index and Eigenvalue for
        plotting the spectrum. Uses the input AreaElement and Normals when present, else
        computes and adds them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>Any point set; its points, and its AreaElement and Normals arrays when present, are used.</Documentation>
      </InputProperty>
      <OutputPort name="Output" index="0"/>
      <OutputPort name="Spectrum" index="1"/>
      <IntVectorProperty name="NumberOfEigenpairs" command="SetNumberOfEigenpairs"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>How many of the smallest eigenpairs to compute, the constant mode included. Default 20, range 1-10000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors"
                         number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="3" max="1000"/>
        <Documentation>Number k of nearest neighbours for the normals, the area elements and the point spacing, when they are computed. Default 20, range 3-1000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Area-element neighbourhood radius delta in coordinate units. 0 (default) selects RadiusFactor times the local point spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" command="SetRadiusFactor"
                            number_of_elements="1" default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="20"/>
        <Documentation>delta in multiples of the local point spacing when Radius is 0. Default 3, range 1-20.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelWidth" command="SetKernelWidth"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Heat kernel width t in squared coordinate units. 0 (default) selects KernelWidthFactor times the squared median point spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelWidthFactor" command="SetKernelWidthFactor"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>t in multiples of the squared median spacing when KernelWidth is 0. Default 1, range 0.1-100.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KernelSupport" command="SetKernelSupport"
                            number_of_elements="1" default_values="9"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="50"/>
        <Documentation>Kernel cut-off: pairs farther apart than sqrt(4 t KernelSupport) get no weight. Default 9, range 1-50.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
        <View type="XYChartView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
