<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTAlign" class="vtkHTAlign" label="HT Align">
      <Documentation
        short_help="Brings a transfer's target onto its source by a similarity, so that the target's layout follows the source's."
        long_help="Computes the similarity (scale, rotation, translation) that brings the target onto the source, and the source's frame carried over by its rotation (AlignedFrame): partition the target with HT Boundary Partition, Frame = Aligned, so that its layout corresponds to the source's.">
        A structure transfer sends a point of the source to the point of the target with the
        same (u, v, w): the two layouts (front, back, left, right, top, bottom) must correspond.
        Connect the target's tet mesh (HT Tetrahedralize) as Target and the source's
        parameterized mesh (HT Cuboid Map, Solid, or HT Boundary Partition) as Source.
        Methods: Moments matches centroids, spreads and principal axes, the axes' signs
        settled by the third moments (a warning when the shape is nearly mirror-symmetric and
        they cannot be); ICP (the default) refines that with VTK's iterative closest point
        in similarity mode, started from every rotation the moments allow and from the
        target's own pose, keeping the closest fit; Landmarks takes the least-squares
        similarity of corresponding points (Source Landmarks and Target Landmarks, the same
        points in the same order, e.g. points picked in the render view with Interactive
        Select Points On and extracted with Extract Selection); None is the identity. The
        map itself is computed on the target where it is: only the frame follows. Field data:
        AlignmentMethod, AlignmentScale, AlignmentRotation, AlignmentTranslation,
        AlignmentRms (relative to the source's diagonal), AlignmentAmbiguity, AlignedFrame.
        The second output is the target moved onto the source, to look at the fit.
      </Documentation>
      <InputProperty name="Target" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The target shape: its tet mesh (HT Tetrahedralize), or its surface.</Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The source's parameterized mesh (HT Cuboid Map Solid, HT Harmonic Forms or HT Boundary Partition), whose PartitionFrame is carried over.</Documentation>
      </InputProperty>
      <InputProperty name="SourceLandmarks" label="Source Landmarks" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional (Method = Landmarks): points on the source, e.g. picked in the render view and extracted; only their points are read, in order.</Documentation>
      </InputProperty>
      <InputProperty name="TargetLandmarks" label="Target Landmarks" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional (Method = Landmarks): the corresponding points on the target, in the same order.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Moments"/>
          <Entry value="2" text="ICP"/>
          <Entry value="3" text="Landmarks"/>
        </EnumerationDomain>
        <Documentation>How the target is brought onto the source (see the filter's help).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IcpIterations" label="ICP Iterations" command="SetIcpIterations" number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Iterations of ICP per start.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Target" index="0"/>
      <OutputPort name="Aligned Copy" index="1"/>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
