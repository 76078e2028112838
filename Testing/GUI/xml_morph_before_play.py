"""Run in the GUI's Python shell by xml_morph.xml after File > Load State and before the VCR
toolbar's clicks: checks the pipeline that the Load State dialogs made (the three readers'
files found under Data/, the demo's 17 sources, the morph's 11 time steps), and records the
animation time and the knot's bounds (HT Morph's Structure port) at each tick of the
animation scene, for xml_check_morph.py. Writes the result file (failing) in case the clicks
stop before that script."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import DATA  # noqa: E402


def checks(j):
    from paraview import simple
    readers = [proxy for proxy in simple.GetSources().values() if proxy.GetXMLName() == "XMLPolyDataReader"]
    found = sorted(os.path.realpath(proxy.FileName[0]) for proxy in readers)
    j.check(len(readers) == 3 and all(path.startswith(os.path.realpath(DATA) + os.sep) and os.path.isfile(path)
                                      for path in found),
            f"the readers' files were not found under Data/: {found}")
    sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
    j.check(len(sources) == 17, f"the state made {len(sources)} sources, not 17")
    j.note(f"state loaded: {len(sources)} sources, readers of {[os.path.basename(p) for p in found]}")
    for name in ("blob cuboid map", "sphere cuboid map", "knot transfer", "morph", "blob checkerboard"):
        proxy = sources.get(name)
        if j.check(proxy is not None, f"no {name} in the loaded state"):
            j.check(proxy.GetDataInformation(0).GetNumberOfPoints() > 0, f"{name} is empty")
    morph = sources.get("morph")
    if morph is None:
        return
    steps = list(morph.TimestepValues)
    j.check(len(steps) == 11, f"the morph has {len(steps)} time steps, 11 expected")
    played = []

    def on_tick(caller, event):
        played.append((caller.GetSceneTime(), morph.GetDataInformation(2).GetBounds()))

    scene = simple.GetAnimationScene()
    scene.GetClientSideObject().AddObserver("AnimationCueTickEvent", on_tick)
    gui_journey.xml_morph = {"journey": j, "played": played, "steps": steps}


journey = gui_journey.Journey()
journey.check_now(checks)
if not hasattr(gui_journey, "xml_morph"):
    journey.failures.append("xml_morph_before_play.py did not get to the morph")
    journey.write_result()
else:  # not finished: xml_check_morph.py writes the result
    journey.failures.append("the clicks stopped between xml_morph_before_play.py and xml_check_morph.py")
    journey.write_result()
    journey.failures.pop()
