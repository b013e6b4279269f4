#include "ril_interpreter/graph_render.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <memory>

namespace ril_interpreter {

bool renderDot(const std::string& dot, const std::string& format, const std::string& path,
               std::string* error) {
  const std::unique_ptr<GVC_t, decltype(&gvFreeContext)> gvc(gvContext(), gvFreeContext);
  if (!gvc) {
    *error = "Graphviz could not be initialised";
    return false;
  }
  const std::unique_ptr<Agraph_t, decltype(&agclose)> graph(agmemread(dot.c_str()), agclose);
  if (!graph) {
    *error = "Graphviz could not parse the DOT text";
    return false;
  }
  if (gvLayout(gvc.get(), graph.get(), "dot") != 0) {
    *error = "Graphviz could not lay out the graph";
    return false;
  }
  const int rendered = gvRenderFilename(gvc.get(), graph.get(), format.c_str(), path.c_str());
  gvFreeLayout(gvc.get(), graph.get());
  if (rendered != 0) {
    *error = "Graphviz could not write " + path + " as " + format;
    return false;
  }
  return true;
}

}  // namespace ril_interpreter
