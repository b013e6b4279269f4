"""The layering of docs/architecture.md, read from the sources and the built binaries:
- no package but the simulator itself, the system tests and the evaluation (route_evaluation,
  route_grounding) depends on, includes or links ode_humanoid_sim, apart from tests and benches
  that use its renderer as a judge;
- no core library (every add_library whose name does not end in _ros) includes a ROS header,
  directly or through the project's own headers.
Each rule is also checked to catch a breach of it, on a made-up source.
"""
import pathlib
import re
import subprocess
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SRC = ROOT / "src"
SIMULATOR = "ode_humanoid_sim"
# May depend on the simulator: itself, the judges and the evaluation.
EVALUATION = {SIMULATOR, "ril_system_tests", "route_evaluation", "route_grounding"}
# Where a package's sources may use the simulator as a judge.
JUDGE_DIRS = {"test", "bench"}
ROS_HEADER = re.compile(r"^(ros|rosbag|roslib|tf2|tf2_ros|tf2_eigen|tf2_msgs|tf2_geometry_msgs|actionlib|"
                        r"actionlib_msgs|message_filters|image_transport|\w+_msgs|std_srvs|rosgraph_msgs)/")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
ADD_LIBRARY = re.compile(r"add_library\(\s*(\w+)([^)]*)\)", re.S)


def packages():
    """Package name -> its folder, for every package of the workspace (ril_system_tests is tests/)."""
    out = {}
    for xml in sorted(SRC.glob("*/package.xml")):
        out[ET.parse(xml).getroot().findtext("name")] = xml.parent.resolve()
    return out


def run_dependencies(package_xml):
    """The packages a package needs to build or run (not its test_depend)."""
    root = ET.parse(package_xml).getroot()
    return {e.text.strip() for tag in ("depend", "build_depend", "exec_depend", "build_export_depend")
            for e in root.findall(tag)}


def product_sources(folder):
    """The package's C++ files outside its tests and benches."""
    return [p for p in folder.rglob("*") if p.suffix in (".cpp", ".h") and
            not JUDGE_DIRS & set(p.relative_to(folder).parts[:-1])]


def includes_simulator(path):
    return any(i.startswith(SIMULATOR + "/") for i in INCLUDE.findall(path.read_text(errors="replace")))


def core_libraries(folder):
    """(library, [source files]) of every add_library of the package not ending in _ros."""
    cmake = (folder / "CMakeLists.txt").read_text()
    cmake = re.sub(r"#.*", "", cmake)
    out = []
    for name, body in ADD_LIBRARY.findall(cmake):
        if name.endswith("_ros"):
            continue
        out.append((name, [folder / s for s in body.split() if s.endswith(".cpp")]))
    return out


def include_roots():
    """Where the project's own headers are found: every package's include/ and src/."""
    return [f / d for f in packages().values() for d in ("include", "src")]


def resolve(name, including, roots):
    for base in [including.parent] + roots:
        if (base / name).is_file():
            return base / name
    return None


def ros_includes(source, roots):
    """The ROS headers `source` includes, directly or through project headers: (header, via)."""
    seen, found, todo = set(), [], [source]
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        for name in INCLUDE.findall(path.read_text(errors="replace")):
            if ROS_HEADER.match(name):
                found.append((name, path))
            else:
                header = resolve(name, path, roots)
                if header is not None:
                    todo.append(header)
    return found


def test_only_the_evaluation_depends_on_the_simulator():
    offenders = [name for name, folder in packages().items()
                 if name not in EVALUATION and SIMULATOR in run_dependencies(folder / "package.xml")]
    assert offenders == []


def test_no_product_source_outside_the_evaluation_includes_the_simulator():
    offenders = [str(p.relative_to(ROOT)) for name, folder in packages().items() if name not in EVALUATION
                 for p in product_sources(folder) if includes_simulator(p)]
    assert offenders == []


def elf_needed(binary):
    out = subprocess.run(["readelf", "-d", str(binary)], capture_output=True, text=True, check=False).stdout
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)


def test_no_built_library_or_node_outside_the_evaluation_links_the_simulator():
    lib = ROOT / "devel" / "lib"
    if not lib.is_dir():
        pytest.skip("the workspace is not built (devel/lib)")
    products = [p for p in lib.glob("lib*.so") if not p.name.startswith(("lib" + SIMULATOR, "libroute_grounding"))]
    for name, folder in packages().items():
        if name in EVALUATION:
            continue
        nodes = re.findall(r"add_executable\(\s*(\w+_node)\b", (folder / "CMakeLists.txt").read_text())
        products += [lib / name / n for n in nodes]
    assert len(products) >= 12, products  # the libraries of seven packages and their nodes
    missing = [str(p) for p in products if not p.is_file()]
    assert missing == []
    offenders = {p.name: n for p in products for n in elf_needed(p) if n.startswith("lib" + SIMULATOR)}
    assert offenders == {}


def test_no_core_library_includes_a_ros_header():
    roots = include_roots()
    libraries = [(name, sources) for folder in packages().values() for name, sources in core_libraries(folder)]
    assert {"ril_common", "ril_common_maps", "footstep_planner", "obstacle_map", "route_follower",
            "landmark_anchoring", "ril_interpreter", SIMULATOR} <= {n for n, _ in libraries}
    offenders = [(name, str(src.relative_to(ROOT)), header, str(via.relative_to(ROOT)))
                 for name, sources in libraries for src in sources for header, via in ros_includes(src, roots)]
    assert offenders == []


def test_the_checks_catch_a_breach(tmp_path):
    core = tmp_path / "pkg" / "src" / "core.cpp"
    header = tmp_path / "pkg" / "include" / "pkg" / "helper.h"
    header.parent.mkdir(parents=True)
    core.parent.mkdir(parents=True)
    header.write_text('#pragma once\n#include <ros/time.h>\n#include "ode_humanoid_sim/simulator.h"\n')
    core.write_text('#include "pkg/helper.h"\n#include <vector>\n')
    (tmp_path / "pkg" / "CMakeLists.txt").write_text(
        "add_library(pkg src/core.cpp)  # core\nadd_library(pkg_ros src/node.cpp)\n")
    assert [n for n, _ in core_libraries(tmp_path / "pkg")] == ["pkg"]
    assert ros_includes(core, [tmp_path / "pkg" / "include"]) == [("ros/time.h", header)]
    assert includes_simulator(header) and not includes_simulator(core)
    (tmp_path / "pkg" / "test").mkdir()
    (tmp_path / "pkg" / "test" / "judge.cpp").write_text('#include "ode_humanoid_sim/renderer.h"\n')
    assert sorted(p.name for p in product_sources(tmp_path / "pkg")) == ["core.cpp", "helper.h"]
