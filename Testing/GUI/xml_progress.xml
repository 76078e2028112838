<?xml version="1.0" ?>
<!-- Journey 4 clicked in the real ParaView window (run_xml_test.sh, ctest gui.xml_progress):
     File > Open Data/blob.vtp, Apply; Filters > Harmonic Transfer > HT Tetrahedralize (Target
     Vertices 3000), HT Boundary Partition, HT Harmonic Forms, Apply each; HT Cuboid Map from
     the menu; the GUI's Python shell runs xml_progress_watch.py, which grabs the window at
     two progress events of HT Cuboid Map (after the status bar got them); Apply runs HT Cuboid
     Map; then xml_check_progress.py checks the events and that the grabs show the status
     bar's progress bar filled in proportion to the progress, and empty after the run.
     $PARAVIEW_DATA_ROOT is the repository (the data directory given to paraview). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileOpen" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/Data/blob.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Harmonic Transfer" command="activate" arguments="HTTetrahedralize" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/TargetVertices/LineEdit0" command="set_string" arguments="3000" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/outputWidgetDock/qt_dockwidget_closebutton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Harmonic Transfer" command="activate" arguments="HTBoundaryPartition" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Harmonic Transfer" command="activate" arguments="HTHarmonicForms" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Harmonic Transfer" command="activate" arguments="HTCuboidMap" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_View" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="exec(open('$PARAVIEW_DATA_ROOT/Testing/GUI/xml_progress_watch.py').read())&#xA;" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="exec(open('$PARAVIEW_DATA_ROOT/Testing/GUI/xml_check_progress.py').read())&#xA;" />
</pqevents>
