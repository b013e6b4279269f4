// Output forms: canonical RIL round trip, JSON and DOT structure, diagnostic text.
#include "test_util.h"

#include "ril_interpreter/topological_map.h"

namespace ril_interpreter {
namespace {

const std::string kGolden = RIL_GOLDEN_DIR;

TEST(Format, CanonicalRilReadsBackToTheSameScript) {
  for (const char* file : {"/fig2_townhall_to_railway.ril", "/fig2_townhall_to_railway.en"}) {
    const std::string text = readFile(kGolden + file);
    const std::string ril = canonicalRil(text);
    EXPECT_EQ(script(ril, Language::kRil), script(text)) << file;
  }
}

TEST(Format, CanonicalRilShowsDefaultsAndSkips) {
  EXPECT_EQ(canonicalRil("$STOP(Lidl)\n$JUMP()\n"), "$STOP(AT, Lidl)\n# skipped: $JUMP()\n");
}

TEST(Format, JsonCarriesEveryActionWithItsScriptLine) {
  const SymbolicRoute route = interpret(readFile(kGolden + "/fig2_townhall_to_railway.ril"));
  const std::string json = routeToJson(route, shippedInterpreter().lexicon());
  EXPECT_EQ(json.front(), '{');
  EXPECT_NE(json.find("\"executable\":true"), std::string::npos);
  EXPECT_NE(json.find("\"language\":\"ril\""), std::string::npos);
  EXPECT_NE(json.find("{\"segment\":3,\"action\":\"VIEW\",\"variables\":[\"x\",\"p2\"]"),
            std::string::npos);
  EXPECT_NE(json.find("\"feature_class\":\"Symbol\""), std::string::npos);
  EXPECT_NE(json.find("\"script\":\"3-!VIEW(x,p2);;LOC(p2,RIGHT(LM3,rsys5));;LM3( KarStadt,Symbol)\""),
            std::string::npos);
  EXPECT_NE(json.find("\"source_instruction\":\"$PASS(KarStadt, RIGHT)\""), std::string::npos);
  size_t actions = 0;
  for (size_t at = json.find("\"action\":"); at != std::string::npos; at = json.find("\"action\":", at + 1))
    ++actions;
  EXPECT_EQ(actions, route.actions.size());
}

TEST(Format, JsonEscapesControlCharactersAndQuotes) {
  const SymbolicRoute route = interpret("$PASS(\"Lidl\x01\", LEFT)");
  const std::string json = routeToJson(route, shippedInterpreter().lexicon());
  EXPECT_NE(json.find("\\u0001"), std::string::npos);
  EXPECT_NE(json.find("\\\"Lidl"), std::string::npos);
  EXPECT_EQ(json.find('\x01'), std::string::npos);
}

TEST(Format, DotHasEveryNodeAndEdge) {
  const SymbolicRoute route = interpret(readFile(kGolden + "/fig2_townhall_to_railway.ril"));
  const TopologicalMap map = buildTopologicalMap(route, shippedInterpreter().lexicon());
  const std::string dot = mapToDot(map);
  EXPECT_EQ(dot.rfind("digraph route {", 0), 0u);
  size_t arrows = 0;
  for (size_t at = dot.find(" -> "); at != std::string::npos; at = dot.find(" -> ", at + 1)) ++arrows;
  EXPECT_EQ(arrows, map.edges.size());
  for (const TopoNode& n : map.nodes) EXPECT_NE(dot.find("\"" + n.id + "\" [label="), std::string::npos);
  // Relations join nodes of one rank: their words are xlabels, never labels (graphviz's
  // flat-edge labelling frees memory twice; tests/pytest/test_ril_parse_cli.py draws one).
  for (size_t at = dot.find("rank=same"); at != std::string::npos; at = dot.find("rank=same", at + 1)) {
    const size_t line = dot.rfind("\n", dot.rfind("\n", at) - 1) + 1;  // the edge's line, before it
    const std::string edge = dot.substr(line, dot.find('\n', line) - line);
    EXPECT_NE(edge.find("xlabel=\""), std::string::npos) << edge;
    EXPECT_EQ(edge.find(" label=\""), std::string::npos) << edge;
  }
}

TEST(Format, DiagnosticTextNamesSourceLineColumnAndExpectation) {
  Diagnostic d{Severity::kWarning, {3, 7}, "ignored 'x'", "$GO(...)", true};
  EXPECT_EQ(formatDiagnostic(d, "route.ril"), "route.ril:3:7: warning: ignored 'x' (expected: $GO(...))");
}

}  // namespace
}  // namespace ril_interpreter
