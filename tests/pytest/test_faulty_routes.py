"""The faulty routes of issue 7 (tests/data/routes/faulty/) as the interpreter reads them, and
as their metadata says: one wrong instruction is executed with its default and reported; two
consecutive wrong instructions refuse the route before the robot moves (DESIGN.md, the
paper's robustness rules)."""
import json
import subprocess

import yaml

from sketch_tools import ROOT, tool

FAULTY = ROOT / "tests" / "data" / "routes" / "faulty"
ROUTES = ROOT / "tests" / "data" / "routes"


def parse(path, fmt="json"):
    result = subprocess.run([str(tool("ril_parse")), "--format", fmt, str(path)],
                            capture_output=True, text=True, timeout=60)
    return result.returncode, result.stdout, result.stderr


def errors(record):
    return [d for d in record["diagnostics"] if d["severity"] == "error"]


def test_one_wrong_instruction_runs_with_the_default_and_is_reported():
    meta = yaml.safe_load((FAULTY / "one_wrong_instruction.yaml").read_text())
    rc, out, err = parse(ROOT / meta["route"])
    assert rc == 0, err
    record = json.loads(out)
    assert record["executable"] is True
    found = errors(record)
    assert [(d["line"], d["column"], d["repaired"]) for d in found] == \
        [(w["line"], w["column"], w["repaired"]) for w in meta["wrong_instructions"]]
    for d, w in zip(found, meta["wrong_instructions"]):
        assert d["message"] == w["message"] and d["expected"]
    # With the default filled in it is station_to_lidl, the same script and destination.
    twin = yaml.safe_load((ROUTES / "station_to_lidl.yaml").read_text())
    assert parse(ROOT / meta["route"], "fig4")[1] == parse(ROOT / twin["route"], "fig4")[1]
    assert parse(ROOT / meta["route"], "ril")[1] == parse(ROOT / twin["route"], "ril")[1]
    assert meta["destination"] == twin["destination"] and meta["start"] == twin["start"]
    assert meta["expect"] == "arrive" and "wrong_instruction" in meta["reports"]


def test_two_consecutive_wrong_instructions_refuse_the_route():
    meta = yaml.safe_load((FAULTY / "two_wrong_instructions.yaml").read_text())
    rc, out, err = parse(ROOT / meta["route"])
    assert rc == 1
    record = json.loads(out)
    assert record["executable"] is False
    found = errors(record)
    wrong, refusal = found[:-1], found[-1]
    assert [(d["line"], d["column"], d["message"]) for d in wrong] == \
        [(w["line"], w["column"], w["message"]) for w in meta["wrong_instructions"]]
    assert (refusal["line"], refusal["column"]) == (meta["refusal"]["line"], meta["refusal"]["column"])
    assert refusal["message"].startswith(meta["refusal"]["message"])
    assert "route refused" in err and "lines 6 and 7" in err
    assert meta["expect"] == "refuse" and "refused" in meta["reports"]


def test_every_faulty_route_has_metadata():
    assert sorted(p.stem for p in FAULTY.glob("*.ril")) == sorted(p.stem for p in FAULTY.glob("*.yaml"))
