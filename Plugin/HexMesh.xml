<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTHexMesh" class="vtkHTHexMesh" label="HT Hex Mesh">
      <Documentation
        short_help="A hexahedral mesh of the shape from a regular grid of the cuboid."
        long_help="Maps a regular grid of the parameter cube back into the shape, pads it with a boundary layer and untangles it, giving an unstructured hexahedral mesh with its scaled-Jacobian quality.">
        Each grid point (i, j, k) of the unit cube of (u, v, w) is located in the shape's mesh
        in parameter space and mapped back into the shape. With Padding the grid is shrunk
        into the cube's interior and one layer of hexahedra joins it to the surface, so that
        no hexahedron has two faces on the surface. With Optimize the mesh's interior points
        are moved to untangle it and improve its quality (a foldover-free energy on each
        hexahedron's corner tetrahedra); its surface points slide on the surface (Slide
        Surface) or stay. The output is an
        unstructured grid of hexahedra with the cell array ScaledJacobian (1 for a perfect
        cube, 0 or less for an inverted cell) and the point arrays UVW and OnSurface; the
        field data counts inverted hexahedra before and after the optimization.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>A parameterized shape (HT Cuboid Map, Solid).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3" default_values="9 9 9">
        <IntRangeDomain name="range" min="2 2 2" max="1000 1000 1000"/>
        <Documentation>Grid points along u, v and w (with Padding: of the shrunk grid).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>One layer of hexahedra between the shrunk grid and the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Optimize" command="SetOptimize" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Untangle the mesh and optimize its quality; surface points stay.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlideSurface" command="SetSlideSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With Optimize: the surface points slide on the shape's surface; off: they stay where the map puts them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations" number_of_elements="1"
        default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Newton steps of the optimization.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
