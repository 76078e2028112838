<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTTetrahedralize" class="vtkHTTetrahedralize" label="HT Tetrahedralize">
      <Documentation
        short_help="Quality tetrahedral mesh of a closed genus-0 surface (TetGen)."
        long_help="Fills a closed, manifold, genus-0 triangle surface with tetrahedra using TetGen.">
        First stage of the Harmonic Transfer pipeline. The input must be one closed,
        edge-manifold, genus-0 triangle surface (polygons are triangulated). The output is a
        tetrahedral mesh with the point array SurfacePointId (the input point each vertex
        coincides with, -1 for new interior points). Set Target Vertices to choose the mesh
        size: the maximum tet volume is derived from the shape's volume and the count reached is
        reported (field data). By default the input surface is kept unsplit (TetGen -Y).
        The second output is the boundary with the cell array SurfaceCellId (the input cell
        each boundary triangle comes from).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A closed genus-0 triangle surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetVertices" command="SetTargetVertices" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Wanted number of mesh vertices (0: as few as the surface and the quality bound allow).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxVolume" command="SetMaxVolume" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Explicit maximum tetrahedron volume (TetGen -a); 0 means none. Overrides Target Vertices.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1" default_values="1.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Radius-edge ratio quality bound (TetGen -q); 0 disables quality refinement.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinDihedralAngle" command="SetMinDihedralAngle" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="30"/>
        <Documentation>Minimum dihedral angle in degrees for the quality bound (0: TetGen's default).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveSurface" command="SetPreserveSurface" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the input surface triangles unsplit (TetGen -Y). Off lets TetGen refine the surface too.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepLargestComponent" command="SetKeepLargestComponent" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep only the largest connected component of the input (otherwise several components are an error).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairSelfIntersections" command="SetRepairSelfIntersections" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Remove crossing triangles (CGAL, genus kept) and go on; the pairs found and left and the Hausdorff distance to the input are in the field data.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShortEdgeFraction" command="SetShortEdgeFraction" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Edges shorter than this fraction of the mean edge length (isosurfaces of segmentations have them) are collapsed to their midpoints before meshing, where the surface stays closed and no triangle turns over; TetGen would make sliver tets on them. 0 keeps every edge. The count is the field ShortEdgesCollapsed.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckSelfIntersections" command="SetCheckSelfIntersections" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Refuse a surface whose triangles cross (TetGen would fail on it). Off skips the check on surfaces known to be clean.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds TetGen may run before the filter stops with an error (0: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IgnoreMemoryEstimate" command="SetIgnoreMemoryEstimate" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Mesh even when the estimated peak memory of the size asked for exceeds the memory available. Off (the default), such a size is an error naming the estimate and the memory available, before TetGen runs.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EstimateForOptimizedMap" command="SetEstimateForOptimizedMap" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Optimized map"/>
          <Entry value="0" text="Harmonic map"/>
        </EnumerationDomain>
        <Documentation>The map the memory estimate is for: the optimized map (the default, what Cuboid Map computes with Enforce Bijectivity on) needs several times the memory of the harmonic map, more so on larger meshes.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Tetrahedra" index="0"/>
      <OutputPort name="Boundary" index="1"/>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
