// Writes the generated test maps (footstep_planner/test_maps.h) as map_server maps:
//   make_test_maps OUT_DIR [--resolution M]   ->  OUT_DIR/<name>.yaml + <name>.pgm
// Each map at its own resolution (test_maps::nativeResolution: 1 cm, s_walls and large_rooms
// 5 cm, fine_rooms 2 cm) unless --resolution gives one for all.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "footstep_planner/test_maps.h"

int main(int argc, char** argv) {
  std::string out;
  double resolution = 0;  // each map's own
  bool bad = false;
  for (int i = 1; i < argc && !bad; ++i) {
    const std::string arg = argv[i];
    if (arg == "--resolution" && i + 1 < argc) {
      char* end = nullptr;
      resolution = std::strtod(argv[++i], &end);
      bad = *end != '\0' || !(resolution > 0);
    } else if (out.empty() && arg.rfind("-", 0) != 0) {
      out = arg;
    } else {
      bad = true;
    }
  }
  if (bad || out.empty()) {
    std::cerr << "usage: make_test_maps OUT_DIR [--resolution M (default: each map's own, 0.01-0.05)]\n";
    return 2;
  }
  try {
    std::filesystem::create_directories(out);
    for (const std::string& name : footstep_planner::test_maps::names()) {
      const std::string yaml = out + "/" + name + ".yaml";
      ril_common::saveMapServerMap(footstep_planner::test_maps::make(name, resolution), yaml);
      std::cout << yaml << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make_test_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
