#!/usr/bin/python3
"""The footstep planner benchmark: plan_footsteps on every query of queries.yaml (one process
per query, so that its peak memory is its own), then a table of the figures, their medians and
the issue's targets. Run through scripts/plan_bench.sh."""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys

import yaml

TARGET_FIRST_MS = 10.0
TARGET_CONVERGED_MS = 500.0
TARGET_MEMORY_MB = 50.0
# What optimum_1cm of queries.yaml is (the set's own lattice: the reference planner's).
OPTIMUM_OPTIONS = {"initial_epsilon": 1.0, "search": {"max_states": 8000000, "refine": False}}
DEFAULT_SET = pathlib.Path(__file__).resolve().parent.parent / "config" / "footsteps_asimo.yaml"


def with_options(set_file, options, out):
    """The footstep set's file with the benchmark's options set over it (nested keys; a flat
    "a/b" key of the file that names the same option is replaced too), written to `out`."""
    doc = yaml.safe_load(set_file.read_text()) or {}
    for section, values in options.items():
        if not isinstance(values, dict):  # a top-level key
            doc[section] = values
            continue
        for key, value in values.items():
            doc.pop("%s/%s" % (section, key), None)
            doc.setdefault(section, {})[key] = value
    out.write_text("# %s with the benchmark's options (queries.yaml) over it\n%s" % (
        set_file, yaml.safe_dump(doc, sort_keys=False)))
    return out


def main():
    here = pathlib.Path(__file__).resolve().parent
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--devel", type=pathlib.Path, required=True,
                        help="devel/lib/footstep_planner with plan_footsteps and make_test_maps")
    parser.add_argument("--out", type=pathlib.Path, required=True, help="maps, JSON and PNGs go here")
    parser.add_argument("--queries", type=pathlib.Path, default=here / "queries.yaml")
    parser.add_argument("--footsteps", type=pathlib.Path, default=DEFAULT_SET,
                        help="footstep set (default: config/footsteps_asimo.yaml, plan_footsteps' own)")
    parser.add_argument("--set-options", action="store_true",
                        help="plan with the set's file as it is, without the options of the queries file")
    parser.add_argument("--optimum", action="store_true",
                        help="measure optimum_1cm: the set's own lattice, A* (epsilon 1) without a state limit "
                             "and without the refinement (budget 120 s unless --budget is given)")
    parser.add_argument("--budget", type=float, default=None,
                        help="time budget per query in s (default 7, the reference planner's)")
    parser.add_argument("--prefix", default="", help="command put before each run, e.g. 'taskset -c 0'")
    args = parser.parse_args()

    maps = args.out / "maps"
    subprocess.run([str(args.devel / "make_test_maps"), str(maps)], check=True, stdout=subprocess.DEVNULL)
    bench = yaml.safe_load(args.queries.read_text())
    queries = bench["queries"]
    footsteps = args.footsteps
    if args.budget is None:
        args.budget = 120.0 if args.optimum else 7.0
    options = OPTIMUM_OPTIONS if args.optimum else None if args.set_options else bench.get("options")
    if options:
        args.out.mkdir(parents=True, exist_ok=True)
        footsteps = with_options(args.footsteps, options, args.out / "footsteps.yaml")
    print("footstep set: %s%s" % (args.footsteps, "" if footsteps == args.footsteps else
                                  ", with %s" % json.dumps(options, separators=(", ", ": "))))
    print()
    rows = []
    for q in queries:
        out_json = args.out / (q["name"] + ".json")
        cmd = args.prefix.split() + [
            str(args.devel / "plan_footsteps"), "--map", str(maps / (q["map"] + ".yaml")),
            "--start", ",".join(map(str, q["start"])), "--goal", ",".join(map(str, q["goal"])),
            "--budget", str(args.budget), "--json", str(out_json), "--png", str(args.out / (q["name"] + ".png")),
            "--footsteps", str(footsteps)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode == 2 or not out_json.exists():
            sys.exit("plan_bench: %s failed:\n%s%s" % (" ".join(cmd), run.stdout, run.stderr))
        r = json.loads(out_json.read_text())
        r["name"] = q["name"]
        r["optimum_1cm"] = q.get("optimum_1cm")
        r["peer"] = q.get("peer")
        r["converged"] = r["status"] == "solved" and r["epsilon"] <= 1.0
        # the peak while planning above the resident size before it
        r["plan_memory_mb"] = max(0.0, r["memory_plan_peak_mb"] - r["memory_before_plan_mb"])
        rows.append(r)

    print("| query | status | first solution (ms) | converged (ms) | CPU time (ms) | final epsilon | expansions "
          "| steps | search's cost | cost | vs 1 cm optimum | peak memory (MB) | of it plan() (MB) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        converged = "%.1f" % (1e3 * r["time_total"]) if r["converged"] else "not (%.0f ms%s)" % (
            1e3 * r["time_total"], ", " + r["limit"] if r.get("limit", "none") != "none" else "")
        print("| %s | %s | %.2f | %s | %.1f | %.2f | %d | %d | %.3f | %.3f | %s | %.1f | %.1f |" % (
            r["name"], r["status"], 1e3 * r["time_to_first"], converged, 1e3 * r.get("cpu_time", float("nan")),
            r["epsilon"], r["expansions"],
            len(r["steps"]), r["lattice_cost"], r["cost"],
            "%+.1f %%" % (100 * (r["cost"] / r["optimum_1cm"] - 1)) if r.get("optimum_1cm") else "-",
            r["peak_memory_mb"], r["plan_memory_mb"]))
    solved = [r for r in rows if r["status"] == "solved"]

    def median(key, rs=solved, scale=1.0):
        return scale * statistics.median(r[key] for r in rs) if rs else float("nan")

    conv = [r for r in rows if r["converged"]]
    print("| **median** (%d solved) | | %.2f | %.1f (%d converged) | %.1f | %.2f | %d | %d | %.3f | %.3f | | %.1f | %.1f |" % (
        len(solved), median("time_to_first", scale=1e3), median("time_total", conv, 1e3), len(conv),
        median("cpu_time", conv, 1e3),
        median("epsilon"), median("expansions"), statistics.median(len(r["steps"]) for r in solved) if solved else 0,
        median("lattice_cost"), median("cost"), median("peak_memory_mb", rows), median("plan_memory_mb", rows)))
    print()
    first_ok = [r["name"] for r in rows if r["status"] == "solved" and 1e3 * r["time_to_first"] <= TARGET_FIRST_MS]
    conv_ok = [r["name"] for r in rows if r["converged"] and 1e3 * r["time_total"] <= TARGET_CONVERGED_MS]
    # the same in CPU time (a shared machine's wall time counts the other processes' turns)
    conv_cpu_ok = [r["name"] for r in rows if r["converged"] and 1e3 * r.get("cpu_time", 1e9) <= TARGET_CONVERGED_MS]
    cost_ok = [r["name"] for r in rows if r["status"] == "solved" and r.get("optimum_1cm")
               and r["cost"] <= r["optimum_1cm"] + 5e-4]  # optimum_1cm is given to 3 decimals
    mem_ok = [r["name"] for r in rows if r["peak_memory_mb"] <= TARGET_MEMORY_MB]
    for what, ok in (("first solution <= %g ms" % TARGET_FIRST_MS, first_ok),
                     ("converged (epsilon 1) <= %g ms" % TARGET_CONVERGED_MS, conv_ok),
                     ("converged (epsilon 1) <= %g ms of CPU time (not the target: for a loaded machine)"
                      % TARGET_CONVERGED_MS, conv_cpu_ok),
                     ("cost <= the 1 cm / 64-bin lattice's optimum (queries.yaml optimum_1cm)", cost_ok),
                     ("peak memory <= %g MB" % TARGET_MEMORY_MB, mem_ok)):
        missed = [r["name"] for r in rows if r["name"] not in ok]
        print("target %s: %d of %d queries%s" % (what, len(ok), len(rows),
                                                  "" if not missed else " (missed: %s)" % ", ".join(missed)))
    # queries_large.yaml: the SBPL planner's figures (issue 19) as the bar
    for r in rows:
        if not r.get("peer"):
            continue
        peer = r["peer"]
        print("target %s: first plan sooner than the peer's %g ms: %s (%.1f ms); converged cost below its %g: %s (%s, %.3f)" % (
            r["name"], peer["first_ms"], "met" if r["status"] == "solved" and 1e3 * r["time_to_first"] < peer["first_ms"] else "missed",
            1e3 * r["time_to_first"], peer["cost"], "met" if r["converged"] and r["cost"] < peer["cost"] else "missed",
            "converged" if r["converged"] else "not converged, epsilon %.2f" % r["epsilon"], r["cost"]))
    return 0 if len(solved) == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
