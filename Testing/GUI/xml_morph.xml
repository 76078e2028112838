<?xml version="1.0" ?>
<!-- Journey 2 clicked in the real ParaView window (run_xml_test.sh, ctest gui.xml_morph):
     File > Load State, examples/demo_pipeline.pvsm picked in the file dialog; in the Load
     State Options dialog "Search files under specified directory", the folder Data/ picked
     with its file button, OK; the Output Messages window (HT Tetrahedralize's warning) is
     closed. The GUI's Python shell runs xml_morph_before_play.py (checks the loaded
     pipeline, records the time and the knot's bounds at each tick of the animation). On the
     VCR toolbar: First Frame (the time step box shows 0), Play (it shows 10, the last step).
     Then xml_check_morph.py checks the ticks, and the test baseline option compares the
     view at t = 1 with Baseline/xml_morph.png.
     $PARAVIEW_DATA_ROOT is the repository (the data directory given to paraview). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileLoadServerState" />
  <pqevent object="pqClientMainWindow/FileLoadServerStateDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/examples/demo_pipeline.pvsm" />
  <pqevent object="LoadStateOptionsDialog/scrollArea/qt_scrollarea_viewport/Container/ProxyWidget/LoadStateDataFileOptions/ComboBox" command="activated" arguments="Search files under specified directory" />
  <pqevent object="LoadStateOptionsDialog/scrollArea/qt_scrollarea_viewport/Container/ProxyWidget/DataDirectory/FileChooser/FileButton" command="activate" arguments="" />
  <pqevent object="LoadStateOptionsDialog/scrollArea/qt_scrollarea_viewport/Container/ProxyWidget/DataDirectory/FileChooser/pqFileDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/Data" />
  <pqevent object="LoadStateOptionsDialog/widget/OKButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/outputWidgetDock/qt_dockwidget_closebutton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_View" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="exec(open('$PARAVIEW_DATA_ROOT/Testing/GUI/xml_morph_before_play.py').read())&#xA;" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRFirstFrame" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="0" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/xml_morph_t0.png" width="600" height="225" threshold="10" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRPlay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="10" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/xml_morph_t1.png" width="600" height="225" threshold="10" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="exec(open('$PARAVIEW_DATA_ROOT/Testing/GUI/xml_check_morph.py').read())&#xA;" />
</pqevents>
