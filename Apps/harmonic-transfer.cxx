// harmonic-transfer: the command-line driver (docs/architecture.md). The commands are in
// ParameterizeCommand.cxx, TransferCommand.cxx and BenchCommand.cxx.
#include "Commands.h"

#include "vtkLogger.h"
#include "vtkOutputWindow.h"

#include <iostream>
#include <new>
#include <string>

const char* const kUsage =
  "usage: harmonic-transfer <command> [options]\n"
  "\n"
  "commands:\n"
  "  parameterize --input SURFACE --output DIR [--target-vertices N] [--max-volume V]\n"
  "               [--radius-edge R] [--min-dihedral DEG] [--no-preserve-surface]\n"
  "               [--frame principal|world|rotation|search] [--frame-rotation X,Y,Z]\n"
  "               [--patches FILE | --locked-patches FILE] [--largest-component]\n"
  "               [--repair-self-intersections]\n"
  "               [--no-self-intersection-check] [--tetgen-time-limit SECONDS]\n"
  "               [--short-edge-fraction F]\n"
  "               [--map optimized|harmonic] [--optimize-time-limit SECONDS]\n"
  "               [--newton-solver automatic|direct|amg]\n"
  "               [--no-flat-split] [--ignore-memory-estimate]\n"
  "      Tetrahedralizes a closed genus-0 surface (.obj .stl .ply .vtp .vtk, or a .vtu of\n"
  "      tetrahedra), partitions its boundary into six patches and computes the cuboid\n"
  "      map. Writes DIR/volume.vtu, DIR/cuboid.vtu, DIR/patches.vtp and DIR/report.json.\n"
  "      --frame: the cuboid axes u, v, w (front = +u, left = +v, top = +w): the shape's\n"
  "      principal axes matched to x, y, z, the world axes, or the world axes\n"
  "      turned by --frame-rotation X,Y,Z: degrees about x, y, z as in ParaView's\n"
  "      Transform filter (Rz Rx Ry); given alone it implies --frame rotation. search:\n"
  "      the principal axes and 11 turns of them, each partitioned and solved, and the\n"
  "      one whose map the repair leaves with the fewest inverted tets wins (about 13\n"
  "      solves; an explicit choice: it changes the layout). Default: principal.\n"
  "      --map: optimized (the default) makes the harmonic map one to one and removes\n"
  "      its squeeze by a foldover-free optimization in the layout given; harmonic\n"
  "      keeps the paper's map as solved (--no-bijectivity-repair is the same).\n"
  "      --newton-solver: the optimization's Newton systems by conjugate gradients\n"
  "      preconditioned with a factorization (direct, CHOLMOD) or an AMG hierarchy (amg,\n"
  "      hypre: memory linear in the mesh); automatic (default): amg where a factorization\n"
  "      would cost more than 2e11 flops (about 125k vertices) when built with hypre.\n"
  "      --optimize-time-limit: seconds the optimization may take (default: none); then\n"
  "      the map is kept as far as it got, and report.json says so.\n"
  "      --patches FILE: user labels, a .txt with one label 0..5 per input triangle\n"
  "      (front back left right top bottom) or a surface file with a PatchId cell array.\n"
  "      --locked-patches FILE: labels the automatic partition must keep, a .txt with one\n"
  "      label per input triangle (-1 free, 0..5 locked) or a surface file with a\n"
  "      LockedPatchId cell array.\n"
  "      --ignore-memory-estimate: mesh even when the estimated peak memory of the size\n"
  "      asked for exceeds the memory available (refused by default, with both figures).\n"
  "      --short-edge-fraction F: edges shorter than F times the mean edge length are\n"
  "      collapsed to their midpoints before meshing, where the surface stays closed and\n"
  "      no triangle turns over (default 0.01; 0 keeps the surface as given).\n"
  "\n"
  "  transfer --source S --structure I --target T --output DIR [--frames N]\n"
  "           [--arap-iterations K] [--arap-weight W] [--target-vertices N]\n"
  "           [--map optimized|harmonic] [--ignore-memory-estimate]\n"
  "           [--align none|moments|icp|landmarks] [--source-landmarks F --target-landmarks F]\n"
  "           [--frame principal|world|rotation|search] [--frame-rotation X,Y,Z]\n"
  "           [--source-frame ... --source-frame-rotation X,Y,Z] [--target-frame ...\n"
  "           --target-frame-rotation X,Y,Z] [--source-patches F | --source-locked-patches F]\n"
  "           [--target-patches F | --target-locked-patches F]\n"
  "      Carries the surface I inside S into T through the two cuboid maps (S and T:\n"
  "      surfaces, which are parameterized first, or volume.vtu files written by\n"
  "      parameterize), refines it as rigidly as possible and writes DIR/structure.vtp,\n"
  "      DIR/morph.pvd (N frames of the morphing solid's surface and the structure) and\n"
  "      DIR/report.json (with \"correspondence\": the alignment, both frames, their angle).\n"
  "      The two layouts must correspond (front onto front): S gets its frame by --frame\n"
  "      (as in parameterize; default principal), and T is brought onto S by a similarity\n"
  "      before its layout is chosen, so that T's frame is S's carried over (the map itself\n"
  "      is computed on T where it is). --align: icp (the default: VTK's ICP in similarity\n"
  "      mode, started from the moments' rotations and from T's own pose, the closest fit\n"
  "      kept), moments (principal axes, signs by the third moments), landmarks (the\n"
  "      least-squares similarity of corresponding points: F a .csv of x,y,z lines or a\n"
  "      mesh file's points, the same points in the same order on both), or none (each\n"
  "      shape gets its frame by the same --frame rule on its own; --target-frame... then\n"
  "      sets T's by hand). Frames more than 5 degrees apart after alignment are a warning.\n"
  "      --source-/--target-patches, -locked-patches: labels for one shape, as in\n"
  "      parameterize. A volume.vtu keeps its frame and labels; it is only checked.\n"
  "\n"
  "  bench --input SURFACE --output FILE.json [--target-vertices N] [--repeat R]\n"
  "        [--structure I --target T]\n"
  "      Times every stage R times (min and median), TetGen alone as the yardstick, and\n"
  "      the transfer of I into T when given; peak resident memory. See bench/run.sh.\n";

int fail(const std::string& message)
{
  std::cerr << "harmonic-transfer: error: " << message << "\n";
  return 1;
}

int main(int argc, char** argv)
{
  // Messages reach the user through the collectors as single lines, not VTK's window.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::cout << kUsage;
    return argc < 2 ? 1 : 0;
  }
  const std::string command = argv[1];
  // The memory estimate (MemoryEstimate.h) refuses sizes that cannot fit; an allocation
  // that fails all the same (the estimate ignored, other programs' memory) ends here with
  // a message, the output folder left as it was, rather than in std::terminate.
  try
  {
    if (command == "parameterize")
      return parameterizeCommand(argc, argv);
    if (command == "transfer")
      return transferCommand(argc, argv);
    if (command == "bench")
      return benchCommand(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    return fail("out of memory (an allocation failed): ask for fewer vertices (--target-vertices)");
  }
  return fail("unknown command '" + command + "'\n" + kUsage);
}
