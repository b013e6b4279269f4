#!/usr/bin/python3
"""Every acceptance route of tests/ (tests/route_*.test and the generated tests/generated/*.test,
20 routes) over several seeds (not a test; issue
18's route benchmark, docs/benchmarks.md): each run is the route's rostest (its judge, from the
ground truth) with the seed, which draws the solver's and every sensor's noise, and optionally
a file of sim_node's sensor parameters (e.g. twice the noise). Prints per route and seed
whether the judge passed, the follower's verdict, the steps, and the state estimate's drift at
the end (route_report's odometry_drift: position and heading, per 10 m of the true path), then
the arrival count.

    scripts/route_matrix.py [--seeds 1-3] [--sensors FILE] [--routes NAME,...] [--out DIR]
                            [--arg NAME:=VALUE ...]   # route_run.launch's, e.g. lock_step:=false

Needs the workspace built (scripts/setup.sh). Each run takes 2-6 minutes on this 2-core machine.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[1]
TESTS = ROOT / "tests"
# What tests/CMakeLists.txt gives a route test's own args (add_rostest ARGS).
TEST_ARGS = {"world": str(ROOT / "build" / "ril_system_tests" / "unrecognisable" / "miniature_city.world")}


def routes():
    """name -> the args its .test file gives launch/route_run.launch, $(dirname) resolved."""
    out = {}
    for test in sorted(TESTS.glob("route_*.test")) + sorted((TESTS / "generated").glob("*.test")):
        include = ET.parse(test).getroot().find("include")
        if include is None or not include.get("file", "").endswith("route_run.launch"):
            continue
        args = {a.get("name"): a.get("value").replace("$(dirname)", str(test.parent)) for a in include.findall("arg")
                if a.get("name") != "output_dir"}
        args = {k: TEST_ARGS[k] if v == "$(arg %s)" % k else v for k, v in args.items()}
        out[args["name"]] = args
    return out


def seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def run(args, seed, sensors, extra, out_dir, port):
    """One rostest run; returns (judge passed, summary or None)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "summary.json").unlink(missing_ok=True)
    cmd = ["rostest", "--text", str(TESTS / "launch" / "route_run.launch")]
    cmd += [f"{k}:={v}" for k, v in args.items()] + [f"output_dir:={out_dir}", f"seed:={seed}"]
    if sensors:
        cmd.append(f"sensors:={sensors}")
    cmd += extra
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}")
    log = out_dir / "rostest.log"
    with open(log, "w") as out:
        code = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT, env=env, cwd=ROOT, check=False).returncode
    # rostest --text exits 0 whatever its tests say: its summary tells.
    passed = code == 0 and "* RESULT: SUCCESS" in log.read_text(errors="replace")
    summary = out_dir / "summary.json"
    return passed, json.loads(summary.read_text()) if summary.exists() else None


def cell(value, fmt):
    return "-" if value is None else fmt % value


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", default="1-3")
    ap.add_argument("--sensors", default="", help="sim_node sensor parameters (YAML) over the defaults")
    ap.add_argument("--routes", default="", help="comma-separated names, e.g. route_fig2 (default: every route test)")
    ap.add_argument("--out", default=str(ROOT / "build" / "bench" / "route_matrix"))
    ap.add_argument("--port", type=int, default=11431, help="the ROS master's port for the runs")
    ap.add_argument("--arg", action="append", default=[], metavar="NAME:=VALUE",
                    help="a route_run.launch argument for every run, e.g. lock_step:=false or rtf:=1.5")
    a = ap.parse_args()
    table = routes()
    names = a.routes.split(",") if a.routes else list(table)
    unknown = [n for n in names if n not in table]
    if unknown:
        sys.exit("route_matrix: no route test named %s (known: %s)" % (", ".join(unknown), ", ".join(table)))
    sensors = str(pathlib.Path(a.sensors).resolve()) if a.sensors else ""
    bad = [x for x in a.arg if ":=" not in x]
    if bad:
        sys.exit("route_matrix: --arg %s: expected NAME:=VALUE" % bad[0])
    print("sensors: %s; launch arguments: %s\n" % (sensors or "sim_node's defaults", " ".join(a.arg) or "none"))
    print("| route | seed | judge | follower | steps | drift m | % of distance | heading deg | deg per 10 m | sim s | wall s | RTF |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    passed = total = 0
    for name in names:
        for seed in seeds(a.seeds):
            ok, s = run(table[name], seed, sensors, a.arg, pathlib.Path(a.out) / f"{name}_seed{seed}", a.port)
            total += 1
            passed += ok
            d = (s or {}).get("odometry_drift") or {}
            verdict = "-" if s is None else ("arrived" if s["success"] else "refused/stopped: " + s["reason"][:40])
            sim, wall = (s or {}).get("sim_time"), (s or {}).get("wall_time")
            print("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, seed, "pass" if ok else "FAIL", verdict, cell((s or {}).get("steps_executed"), "%d"),
                cell(d.get("position"), "%.3f"), cell(d.get("percent_of_distance"), "%.2f"),
                cell(None if d.get("heading") is None else d["heading"] * 57.29578, "%.2f"),
                cell(d.get("heading_deg_per_10m"), "%.2f"), cell(sim, "%.1f"), cell(wall, "%.1f"),
                cell(sim / wall if sim and wall else None, "%.2f")), flush=True)
    print("\n%d of %d runs as their tests expect" % (passed, total))


if __name__ == "__main__":
    main()
