<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTBoundaryPartition" class="vtkHTBoundaryPartition" label="HT Boundary Partition">
      <Documentation
        short_help="Six cuboid patches (front, back, left, right, top, bottom) on the boundary."
        long_help="Splits the boundary of a tet mesh into six patches laid out like the faces of a cube.">
        Second stage. Labels each boundary triangle 0..5 (front, back, left, right, top, bottom)
        by the direction its normal points to in a frame (the shape's principal axes matched to
        x, y, z, the world axes, or the world axes turned by a rotation), with short borders,
        and builds a valid cube layout, widened where two borders of a patch come within two
        edges of each other away from their corner. Labels can be locked with a cell array LockedPatchId
        (-1 free, 0..5 locked) on a surface on the second input, or taken whole from its
        PatchId array (Method User Labels). The layout is checked: six disks, each touching
        the four non-opposite patches, 8 corners; an invalid layout stops with the failed
        rule. Output 0 is the tet mesh with the point array PatchMask (bit p: vertex on patch
        p); output 1 the boundary surface with the cell array PatchId. Both carry the
        quality figures as field data (PartitionFidelity, LayoutBorderEdges,
        LayoutRule_*, PatchArea_*, PartitionMethod, PartitionNecksFound, PartitionNecksLeft).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The tet mesh (from HT Tetrahedralize).</Documentation>
      </InputProperty>
      <InputProperty name="LabelledSurface" port_index="1" command="SetInputConnection" null_on_empty="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional: usually the surface the tet mesh was made from. With Method Dominant Normal its cell array LockedPatchId (-1 free, 0..5 = the label the triangle must keep) locks labels; with Method User Labels its cell array PatchId is the complete labelling.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dominant Normal"/>
          <Entry value="1" text="User Labels"/>
        </EnumerationDomain>
        <Documentation>Automatic labelling by normal direction (keeping the locked labels of the second input, if any), or the complete labelling of the second input.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Frame" command="SetFrame" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Principal Axes"/>
          <Entry value="1" text="World Axes"/>
          <Entry value="2" text="Rotation"/>
          <Entry value="3" text="Search"/>
          <Entry value="4" text="Aligned"/>
        </EnumerationDomain>
        <Documentation>Axes u, v, w of the cuboid: front = +u, back = -u, left = +v, right = -v, top = +w, bottom = -w. Principal Axes: the shape's principal axes, each matched to the nearest of x, y, z (so shapes posed alike get the same labels); World Axes: u = x, v = y, w = z; Rotation: the world axes turned by Frame Rotation; Search: the principal axes and 11 turns of them, each partitioned and solved, the one whose cuboid map is left with the fewest inverted tetrahedra after the bijectivity repair wins (about 13 times the cost of one solve; the candidates are in the field data FrameSearch*); Aligned: the frame HT Align wrote on the input (AlignedFrame, the source's frame carried over by the alignment), so that a transfer's target gets a layout that corresponds to the source's.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FrameRotation" label="Frame Rotation" command="SetFrameRotation" number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="-360 -360 -360" max="360 360 360"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Frame" value="2"/>
        </Hints>
        <Documentation>Angles in degrees about x, y, z, the same convention as the Rotate of ParaView's Transform filter: a shape rotated by a Transform with Rotate (a, b, c) and partitioned with Frame Rotation (a, b, c) gets the labels the unrotated shape gets with World Axes (u = R x, v = R y, w = R z, R = Rz Rx Ry).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="PatchArrayName" command="SetPatchArrayName" number_of_elements="1" default_values="PatchId" panel_visibility="advanced">
        <Documentation>Name of the cell array with the user labels on the second input.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LockedArrayName" command="SetLockedArrayName" number_of_elements="1" default_values="LockedPatchId" panel_visibility="advanced">
        <Documentation>Name of the cell array of locked labels on the second input (-1 free, 0..5 locked), used with Method Dominant Normal.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SplitFlatElements" command="SetSplitFlatElements" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Split the tetrahedra that would map to zero volume whatever the solver does (four vertices on one patch, three on a patch border, edges and faces forcing a fold) before the solve.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Patches" index="1"/>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
