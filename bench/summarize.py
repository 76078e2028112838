"""Summarizes bench/results/*.json as the Markdown table of BENCHMARKS.md."""
import glob
import json
import os
import sys

rows = []
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    if path.endswith("quick.json") or os.path.basename(path).startswith("solvers-"):
        continue
    r = json.load(open(path))
    s = r["seconds"]
    med = lambda k: s.get(k, {}).get("median", float("nan"))
    rows.append((os.path.basename(path)[:-5], r["vertices"], r["tetrahedra"], med("tetgen"),
                 med("partition"), med("assemble"), med("solve_u"), med("solve_v"), med("solve_w"),
                 med("scale"), med("integrate"), med("harmonic_total"),
                 med("harmonic_total") / med("tetgen") if med("tetgen") else float("nan"),
                 r["peak_rss_mb"], r["solver"], r["inverted_tetrahedra"],
                 r.get("structure_vertices", 0), med("transfer_locate") + med("transfer_direct") if "transfer_locate" in s else None,
                 med("transfer_arap") if "transfer_arap" in s else None))
print("| case | vertices | tets | TetGen s | partition s | assemble s | solve u | solve v | solve w | scale | integrate | harmonic s | harmonic/TetGen | peak MB | solver | inverted |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for row in rows:
    print("| " + " | ".join(f"{x:.3g}" if isinstance(x, float) else str(x) for x in row[:16]) + " |")
transfers = [row for row in rows if row[17] is not None]
if transfers:
    print()
    print("| transfer case | structure vertices | locate + direct s | ARAP (5 it., incl. factorization) s |")
    print("|---|---|---|---|")
    for row in transfers:
        print(f"| {row[0]} | {row[16]} | {row[17]:.3g} | {row[18]:.3g} |")

solver_files = sorted(glob.glob(os.path.join(sys.argv[1], "solvers-*.json")))
if solver_files:
    print()
    print("| solver comparison | vertices | order | backend | u + v + w s | iterations | max error vs CHOLMOD |")
    print("|---|---|---|---|---|---|---|")
    for path in solver_files:
        r = json.load(open(path))
        for run in r["runs"]:
            solves = run["solves"].values()
            print(f"| {os.path.basename(path)[:-5]} | {r['vertices']} | {r['order']} | {run['backend']} | "
                  f"{run['total_seconds']:.3g} | {' / '.join(str(v['iterations']) for v in solves)} | "
                  f"{max(v['max_error'] or 0 for v in solves):.2g} |")
