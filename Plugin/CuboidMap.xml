<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HTCuboidMap" class="vtkHTCuboidMap" label="HT Cuboid Map">
      <Documentation
        short_help="Scales the forms for orthogonality and integrates them into (u, v, w)."
        long_help="Integrates the three harmonic 1-forms by breadth-first search into the cuboid map, after scaling them so the frames are as orthogonal as possible.">
        Fourth stage. Finds scales c0, c1, c2 minimizing the frame orthogonality energy under
        c0 c1 c2 = volume (which excludes the trivial minimizer c = 0), integrates the scaled
        forms breadth-first from a front vertex and outputs point arrays u, v, w in [0, 1]
        (not clamped: the range is reported), UVW and ParameterCoordinates; cell arrays
        JacobianDeterminant and Orientation (-1 marks inverted tets). Output 1 is the mesh in
        parameter space: the cuboid. Volume-render u, v or w on output 0 to inspect the map.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The output of HT Harmonic Forms.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="BaseVertex" command="SetBaseVertex" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <Documentation>Base vertex of the integration (on the front patch); -1 picks one.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="EnforceBijectivity" command="SetEnforceBijectivity" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Optimize the harmonic map into a one-to-one map with bounded distortion (on by default): the boundary is made one to one onto the cuboid's surface (patch vertices stay in their face, border vertices on their cuboid edge), then the whole map is optimized by a foldover-free energy, with topological flips where no positions untangle a tetrahedron. The field data "InvertedTetrahedra", "NumericallyFlat" and "Bijective" say what is left, and the harmonic map's figures are kept ("InvertedBeforeRepair", "MIPSP99Harmonic", ...). Off: the paper's harmonic map as it is.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IgnoreMemoryEstimate" command="SetIgnoreMemoryEstimate" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Optimize even when the estimated peak memory of the optimization exceeds the memory available. Off (the default), such a mesh is an error naming the estimate (and the harmonic map's) and the memory available, before the optimization starts.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OptimizationTimeLimit" command="SetOptimizationTimeLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds the optimization may take (0: no limit). Past it the map is kept as far as it got; the field data "OptimizationTimedOut" says so and "Bijective" is measured on it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NewtonSolver" command="SetNewtonSolver" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Direct (CHOLMOD)"/>
          <Entry value="2" text="AMG (hypre)"/>
        </EnumerationDomain>
        <Documentation>How the optimization's Newton systems are solved: conjugate gradients preconditioned by a factorization (Direct) or by an AMG hierarchy (AMG: memory linear in the mesh, what meshes of 300k vertices and more need). Automatic: AMG where a factorization would cost more than 2e11 flops (about 125k vertices) when hypre is built in, else Direct.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Solid" index="0"/>
      <OutputPort name="Cuboid" index="1"/>
      <Hints><ShowInMenu category="Harmonic Transfer"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
