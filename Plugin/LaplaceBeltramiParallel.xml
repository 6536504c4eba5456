<ServerManagerConfiguration>
  <!-- The partition filter of distributed runs: in the plugin only when the parallel module
       (Filters/Parallel, LaplaceBeltrami::FiltersParallel) is built. -->
  <ProxyGroup name="filters">
    <SourceProxy name="LaplaceBeltramiDistribute"
                 class="vtkLaplaceBeltramiDistribute"
                 label="Laplace-Beltrami Distribute">
      <Documentation
        long_help="Spreads a point cloud over the MPI ranks of pvbatch or pvserver, for the Laplace-Beltrami filters."
        short_help="Partition a cloud over the ranks.">
        A serial reader (PLY, a one-piece .vtp) puts every point on the first rank. This filter
        partitions the points, with or without vertex cells (the cells of a mesh are dropped),
        into compact, balanced pieces, one per rank, keeping the coordinates' type and value and
        every point array, and adds the point array GlobalPointIds (each point's index in the
        cloud). The Laplace-Beltrami Normals, Area Elements, Operator, Eigenvectors,
        Reconstruction, Spectral Filter (both methods), Signatures and Geodesic Distance filters
        then compute on the distributed cloud with ghost points and give on each rank's points
        the values of a serial run; Skeleton stops with an error on it. On one process it only
        adds GlobalPointIds and vertex cells.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Any data set; only its points and point data are used.</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Laplace-Beltrami"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
