"""The plugin's colour-map presets (Plugin/HTColorMaps.json) for pvpython and the GUI.

Import them once into your ParaView settings, so they appear in the GUI's Choose Preset
dialog too:

    pvpython examples/ht_presets.py [--file PATH/TO/HTColorMaps.json]

or from a pvpython script:

    import ht_presets
    ht_presets.import_presets()
    ht_presets.color_by_checkerboard(display)          # point array Checkerboard
    ht_presets.color_by_checkerboard(display, cells=True)  # cell array CheckerboardCell
"""
import argparse
import os

from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
# In the source tree, and next to the plugin in the build and install trees.
CANDIDATES = [os.path.join(HERE, "..", "Plugin", "HTColorMaps.json")]
NAMES = ("HT Checkerboard", "HT Checkerboard Cells")


def preset_file(plugin=None):
    """The JSON file: next to the plugin library when given, else in the source tree."""
    paths = ([os.path.join(os.path.dirname(plugin), "HTColorMaps.json")] if plugin else []) + CANDIDATES
    for path in paths:
        if os.path.isfile(path):
            return os.path.abspath(path)
    raise FileNotFoundError("HTColorMaps.json not found in " + ", ".join(paths))


def import_presets(path=None, plugin=None):
    """Adds the presets unless ParaView has them already; returns their names."""
    presets = simple.servermanager.vtkSMTransferFunctionPresets.GetInstance()
    if not all(presets.HasPreset(name) for name in NAMES):
        if not simple.ImportPresets(path or preset_file(plugin)):
            raise RuntimeError("ParaView could not import " + (path or preset_file(plugin)))
    missing = [name for name in NAMES if not presets.HasPreset(name)]
    if missing:
        raise RuntimeError("presets missing after the import: " + ", ".join(missing))
    return NAMES


def color_by_checkerboard(display, cells=False):
    """Colours display by the checkerboard of HT Checkerboard with the two-colour preset,
    unlit (ambient 1, diffuse 0).

    The point array's preset has its step at 0 and is applied on its own range [-1, 1],
    not rescaled to the data (whose range is only nearly symmetric)."""
    import_presets()
    # Unlit, so the two colours are the preset's own whatever the slice's orientation.
    display.Ambient, display.Diffuse = 1.0, 0.0
    name = "CheckerboardCell" if cells else "Checkerboard"
    simple.ColorBy(display, ("CELLS" if cells else "POINTS", name))
    lut = simple.GetColorTransferFunction(name)
    lut.ApplyPreset(NAMES[1] if cells else NAMES[0], False)
    lut.AutomaticRescaleRangeMode = "Never"
    if cells:
        lut.RescaleTransferFunction(0.0, 1.0)
    else:
        lut.RescaleTransferFunction(-1.0, 1.0)
    return lut


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--file", help="the presets file (default: Plugin/HTColorMaps.json)")
    args = parser.parse_args()
    print("imported:", ", ".join(import_presets(args.file)))
