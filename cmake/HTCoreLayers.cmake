# The folders of the VTK-free core (Filters/Core), from the bottom of the pipeline to its
# top. A file may include headers of its own folder and of the folders before it, never of
# one after it; folders joined by | stand side by side and do not include each other.
# Filters/Core/CMakeLists.txt builds them into one library, Testing/Core mirrors them, and
# the test core.include_layers (cmake/HTCheckCoreLayers.cmake) checks the rule.
set(HT_CORE_LAYERS Common Surface Partition Harmonic Map "Transfer|Hex")
