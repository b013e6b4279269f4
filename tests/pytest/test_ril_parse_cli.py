"""ril_parse, the interpreter's command line, used as a person would (no roscore)."""
import json
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
RIL_PARSE = ROOT / "devel" / "lib" / "ril_interpreter" / "ril_parse"
GOLDEN = ROOT / "tests" / "data" / "golden"
FIG2_RIL = GOLDEN / "fig2_townhall_to_railway.ril"
FIG2_EN = GOLDEN / "fig2_townhall_to_railway.en"
FIG4 = (GOLDEN / "fig4_townhall_to_railway.sym").read_text()


def ril_parse(*args, stdin=None):
    return subprocess.run([str(RIL_PARSE), *map(str, args)], input=stdin, capture_output=True,
                          text=True, timeout=60)


@pytest.mark.parametrize("route", [FIG2_RIL, FIG2_EN])
def test_golden_routes_print_fig4(route):
    result = ril_parse(route)
    assert result.returncode == 0, result.stderr
    assert result.stdout == FIG4
    assert result.stderr == ""


def test_stdin_and_json_agree_with_fig4():
    result = ril_parse("--format", "json", "-", stdin=FIG2_RIL.read_text())
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert doc["executable"] is True
    assert doc["script"] == FIG4
    assert [a["script"] + "\n" for a in doc["actions"]] == FIG4.splitlines(keepends=True)
    lidl = doc["actions"][5]
    assert lidl["landmarks"][0] == {"id": "LM4", "name": "Lidl", "feature_class": "Symbol",
                                    "definite": True, "appearance_model": "lidl"}
    assert (lidl["line"], lidl["column"]) == (6, 1)


def test_canonical_ril_of_the_english_route_reads_back_to_fig4():
    canonical = ril_parse("--format", "ril", FIG2_EN)
    assert canonical.returncode == 0
    assert canonical.stdout.startswith("$START(LEFT, TownHall)\n")
    again = ril_parse("--language", "ril", "-", stdin=canonical.stdout)
    assert again.stdout == FIG4


def test_map_renders_as_dot_json_png_and_svg(tmp_path):
    png, svg = tmp_path / "map.png", tmp_path / "map.svg"
    dot = ril_parse("--format", "dot", "--map-png", png, "--map-svg", svg, FIG2_RIL)
    assert dot.returncode == 0, dot.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in svg.read_bytes()
    # Graphviz itself reads the DOT back: 24 nodes (12 places, 12 landmarks), 23 edges.
    laid_out = json.loads(subprocess.run(["dot", "-Tjson"], input=dot.stdout, text=True,
                                         capture_output=True, check=True).stdout)
    assert len([o for o in laid_out["objects"] if "nodes" not in o]) == 24  # not subgraphs
    assert len(laid_out["edges"]) == 23
    graph = json.loads(ril_parse("--format", "map-json", FIG2_RIL).stdout)
    assert [n["kind"] for n in graph["nodes"]].count("decision") == 2


def test_map_png_of_relations_within_a_rank_does_not_crash(tmp_path):
    """The route of gen_16_277 (relations between nodes of one rank, each with its words): drawn
    with labels on those edges, graphviz's flat-edge code freed memory twice and ril_parse
    aborted in about one run of four (it lost route_report's topological_map.png twice in a
    suite). Twelve draws in a row."""
    route = ROOT / "tests" / "data" / "routes" / "generated" / "gen_16_277.en"
    for k in range(12):
        png = tmp_path / ("map%d.png" % k)
        done = ril_parse("--format", "map-json", "--map-png", png, route)
        assert done.returncode == 0, "draw %d: exit %d %s" % (k, done.returncode, done.stderr[-200:])
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_refused_route_exits_1_and_names_the_lines(tmp_path):
    route = tmp_path / "bad.ril"
    route.write_text("$START(LEFT, TownHall)\n$TURN()\n$WALTZ()\n")
    result = ril_parse(route)
    assert result.returncode == 1
    assert f"{route}:2:1: error: $TURN is missing its Direction" in result.stderr
    assert f"{route}:3:1: error: unknown command 'WALTZ'" in result.stderr
    assert "route refused" in result.stderr


def test_single_wrong_instruction_still_runs(tmp_path):
    result = ril_parse("-", stdin="$START(LEFT, TownHall)\n$GO(FORWARD)\n$STOP(Lidl)\n")
    assert result.returncode == 0
    assert "<stdin>:3:1: error: $STOP is missing its Pre1|Direction; using the default" in result.stderr
    assert result.stdout.splitlines()[-1] == "2-!BE_AT(x,p2);;LOC(p2,AT(LM2,rsys3));;LM2( Lidl,Symbol)"


def test_size_limit_option(tmp_path):
    result = ril_parse("--max-bytes", "10", FIG2_RIL)
    assert result.returncode == 1
    assert "expected: at most 10 bytes" in result.stderr


def test_bad_lexicon_names_file_and_line(tmp_path):
    lexicon = tmp_path / "lexicon.yaml"
    lexicon.write_text("commands:\n  START: [\n")
    result = ril_parse("--lexicon", lexicon, FIG2_RIL)
    assert result.returncode == 2
    assert f"bad lexicon: {lexicon}:" in result.stderr
    assert "not valid YAML" in result.stderr


@pytest.mark.parametrize("args", [["--format", "xml"], ["--bogus"], ["--language", "latin"],
                                  ["/nonexistent/route.ril"]])
def test_usage_errors_exit_2(args):
    result = ril_parse(*args)
    assert result.returncode == 2
    assert result.stderr.startswith("ril_parse:")
