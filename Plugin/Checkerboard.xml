<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTCheckerboard" class="vtkHTCheckerboard" label="HT Checkerboard">
      <Documentation
        short_help="A solid checkerboard of the cuboid parameters (u, v, w), for slices."
        long_help="Adds a 3D checkerboard of the cuboid map's parameters: slice the result and colour it by Checkerboard with the HT Checkerboard preset to see how the map distorts the cubes.">
        The cuboid of the map is cut into cubes (or into Cells boxes along each of u, v, w
        when Equal Cubes is off) and coloured alternately. Point array Checkerboard: the
        product sin(pi n u) sin(pi n v) sin(pi n w), positive on even boxes and negative on
        odd ones; colour a slice by it with the preset "HT Checkerboard" (a step at 0,
        shipped with the plugin in HTColorMaps.json, range -1 to 1) for crisp borders.
        Cell array CheckerboardCell: the parity (0 or 1) of the box holding each cell's
        centroid. With Cut At Borders (default) the cells are first cut along the boxes'
        borders (the iso-surfaces of u, v and w), so every cell lies in one box and the
        squares are crisp on any slice or surface, coloured by either array. Changing Cells
        does not recompute the map.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>A data set with the point array UVW: HT Cuboid Map (Solid or Cuboid), HT Hex Mesh, HT Field Transfer.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Cells" command="SetCells" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Boxes along the cuboid's longest side (Equal Cubes) or along each of u, v and w.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EqualCubes" command="SetEqualCubes" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Cubes of equal edge in the cuboid (needs the Scales field of HT Cuboid Map); off: Cells boxes along each parameter whatever the cuboid's proportions.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CutAtBorders" command="SetCutAtBorders" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Cut the cells along the boxes' borders (the iso-surfaces of u, v, w), so that each output cell lies in one box: crisp squares, more cells. Off: the input's cells, coloured by their centroids (saw-toothed borders).</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
