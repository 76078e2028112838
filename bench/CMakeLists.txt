# Timing programs, not tests (HT_BUILD_BENCH, on by default; core library only).
#   solver_bench surface.obj [--target N] [--repeat R] [--backends hypre,cholmod] ...
#   solver_bench - --volume mesh.bin ...   (the pipeline's mesh, see export_volume.py)
# (options and output: see the comment at the top of solver_bench.cxx).
add_executable(solver_bench solver_bench.cxx)
target_link_libraries(solver_bench PRIVATE HarmonicTransfer::Core)
