#!/usr/bin/python3
"""Checks that scripts/debian-packages.txt installs everything the project uses.

Every `import` of the project's Python files, every find_package / pkg_check_modules of its
CMake files and every ROS package its launch files start or find must be provided by a Debian
package that the list names, that a listed package depends on (recursively, apt-cache depends)
or that every Debian machine has (Priority: required, what debootstrap's minbase installs).

Which package provides a dependency is asked of the machine, never of a hand list: the file
Python would import, or the CMake config / pkg-config file, is looked up with dpkg -S when it
is installed here, and in the archive's contents index (apt-file) when it is not.

Usage: check_deps.py [--root DIR] [--packages FILE]
Prints one line per missing dependency (file:line, what, the package that provides it) and
exits 1 if there is any; 0 and a one-line summary otherwise. Runs in seconds.
"""
import argparse
import ast
import fnmatch
import functools
import importlib.util
import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

# Folders that are not the project's own sources.
SKIPPED_DIRS = {".git", "build", "devel", "install", "output", "logs", "__pycache__"}


class Dependency:
    """One thing the project uses, where it is used, and the files that would provide it."""

    def __init__(self, kind, name, where, patterns):
        self.kind = kind  # "import", "find_package", "pkg-config", "ros package"
        self.name = name
        self.where = where  # "path:line"
        self.patterns = patterns  # dpkg -S glob patterns of the files that provide it

    def __str__(self):
        return f"{self.where}: {self.kind} {self.name}"


# ---------------------------------------------------------------- the project's own names


def project_files(root):
    """The project's files, each once (symbolic links, such as src/ril_system_tests, skipped)."""
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root)
        if not any(part in SKIPPED_DIRS for part in rel.parts) and path.is_file() and not path.is_symlink():
            yield path


def files_named(root, suffixes=(), names=()):
    return (p for p in project_files(root) if p.suffix in suffixes or p.name in names)


def python_files(root):
    """The .py files and the scripts whose first line names a Python interpreter."""
    for path in project_files(root):
        if path.suffix == ".py":
            yield path
        elif not path.suffix:
            with open(path, "rb") as f:
                first = f.readline(200)
            if first.startswith(b"#!") and b"python" in first:
                yield path


def catkin_package_names(root):
    names = set()
    for xml in files_named(root, names=("package.xml",)):
        try:
            name = ET.parse(xml).getroot().findtext("name")
        except ET.ParseError as error:
            sys.exit(f"check_deps: {xml}: not XML ({error})")
        if name:
            names.add(name.strip())
    return names


def own_module_names(root, pyfiles):
    """Module names the project itself provides: its files, its Python packages, its messages."""
    names = {p.stem for p in pyfiles} | catkin_package_names(root)
    names |= {p.parent.name for p in pyfiles if p.name == "__init__.py"}
    return names


# ---------------------------------------------------------------- what the project uses


def python_dependencies(root, pyfiles, own):
    deps = []
    for path in pyfiles:
        rel = path.relative_to(root)
        try:
            tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(rel))
        except (SyntaxError, UnicodeDecodeError) as error:
            sys.exit(f"check_deps: {rel}: cannot be parsed as Python ({error})")
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                modules = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                modules = [node.module]
            else:
                continue
            for module in modules:
                top = module.split(".")[0]
                if top not in own:
                    deps.append(Dependency("import", top, f"{rel}:{node.lineno}", python_patterns(top)))
    return deps


def python_patterns(module):
    """The files that would provide a top-level module: where this interpreter finds it, and
    where a Debian package would put it (a module found elsewhere, pip's, is not Debian's)."""
    version = f"python3.{sys.version_info.minor}"
    if module in sys.builtin_module_names:
        return [f"/usr/bin/{version}"]
    found = importlib.util.find_spec(module)
    patterns = []
    if found is not None and found.origin and found.origin.startswith("/"):
        patterns.append(found.origin)
    elif found is not None and found.submodule_search_locations:  # a namespace package
        patterns += list(found.submodule_search_locations)
    for base in ("/usr/lib/python3/dist-packages", f"/usr/lib/{version}", f"/usr/lib/{version}/lib-dynload"):
        patterns += [f"{base}/{module}/__init__.py", f"{base}/{module}.py", f"{base}/{module}.cpython-*.so"]
    return patterns


CMAKE_CALL = re.compile(r"\b(find_package|pkg_check_modules|pkg_search_module)\s*\(([^)]*)\)", re.I)
CMAKE_SET = re.compile(r"\bset\s*\(\s*(\w+)\s+([^)]*)\)", re.I)
CMAKE_KEYWORDS = {"REQUIRED", "QUIET", "COMPONENTS", "OPTIONAL_COMPONENTS", "CONFIG", "MODULE",
                  "NO_MODULE", "EXACT", "IMPORTED_TARGET", "GLOBAL", "NO_CMAKE_PATH"}


def cmake_dependencies(root, own):
    deps = []
    for path in files_named(root, suffixes=(".cmake",), names=("CMakeLists.txt",)):
        rel = path.relative_to(root)
        text = re.sub(r"#[^\n]*", "", path.read_text(encoding="utf-8"))
        variables = {m.group(1): m.group(2).split() for m in CMAKE_SET.finditer(text)}
        for call in CMAKE_CALL.finditer(text):
            line = text.count("\n", 0, call.start()) + 1
            args = []
            for word in call.group(2).split():
                ref = re.fullmatch(r"\$\{(\w+)\}", word)
                args += variables.get(ref.group(1), []) if ref else [word]
            where = f"{rel}:{line}"
            if call.group(1).lower() == "find_package":
                deps += find_package_dependencies(args, where, own)
            else:
                for module in args[1:]:
                    if module.upper() not in CMAKE_KEYWORDS:
                        name = re.split(r"[<>=]", module)[0]
                        deps.append(Dependency("pkg-config", name, where, [f"/usr/*/pkgconfig/{name}.pc"]))
    return deps


def find_package_dependencies(args, where, own):
    name, rest = args[0], args[1:]
    deps = []
    if name not in own:
        deps.append(Dependency("find_package", name, where, cmake_config_patterns(name)))
    if name == "catkin" and "COMPONENTS" in rest:
        for component in rest[rest.index("COMPONENTS") + 1:]:
            if component.upper() not in CMAKE_KEYWORDS and component not in own:
                deps.append(Dependency("catkin component", component, where, cmake_config_patterns(component)))
    return deps


def cmake_config_patterns(name):
    return [f"/usr/*/{name}Config.cmake", f"/usr/*/{name.lower()}-config.cmake", f"/usr/*/Find{name}.cmake"]


ROS_PACKAGE_REF = re.compile(r'\bpkg="([^"$]+)"|\$\(find ([^)\s]+)\)')


def launch_dependencies(root, own):
    deps = []
    for path in files_named(root, suffixes=(".launch", ".test")):
        rel = path.relative_to(root)
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            for match in ROS_PACKAGE_REF.finditer(line):
                name = match.group(1) or match.group(2)
                if name not in own:
                    deps.append(Dependency("ros package", name, f"{rel}:{number}",
                                           [f"/usr/share/{name}/package.xml"]))
    return deps


# ---------------------------------------------------------------- who provides it


def run(command):
    return subprocess.run(command, capture_output=True, text=True, check=False).stdout


# The files dpkg -S lists at once for the glob patterns of CMake, pkg-config and ROS packages
# (one pattern per dependency made it scan the database a hundred times).
INSTALLED_GLOBS = ("*Config.cmake", "*-config.cmake", "*/Find*.cmake", "*/pkgconfig/*.pc",
                   "/usr/share/*/package.xml")


def installed_files(patterns):
    """One dpkg -S over the exact paths and INSTALLED_GLOBS: {installed file: its packages}."""
    exact = {p for p in patterns if "*" not in p}
    owners_of = {}
    for line in run(["dpkg", "-S", *sorted(exact), *INSTALLED_GLOBS]).splitlines():
        if ": " in line and not line.startswith(("diversion ", "dpkg-query:")):
            owners, path = line.split(": ", 1)
            owners_of.setdefault(path, set()).update(o.strip().split(":")[0] for o in owners.split(","))
    return owners_of


def providers_of(patterns, owners_of):
    """The packages of {file: packages} that hold a file matching one of the patterns."""
    return {owner for path, owners in owners_of.items()
            if any(fnmatch.fnmatchcase("/" + path.lstrip("/"), p) for p in patterns) for owner in owners}


def glob_to_regex(pattern):
    return "^" + re.escape(pattern.lstrip("/")).replace(r"\*", ".*") + "$"  # dpkg -S: * takes in /


@functools.lru_cache(maxsize=None)
def apt_file_available():
    return shutil.which("apt-file") is not None


def archive_files(patterns):
    """One apt-file search over the patterns' alternation: {archive file: its packages}.
    Empty when apt-file is not installed."""
    if not patterns or not apt_file_available():
        return {}
    regex = "^(%s)$" % "|".join(glob_to_regex(p)[1:-1] for p in sorted(set(patterns)))
    owners_of = {}
    for line in run(["apt-file", "search", "-x", regex]).splitlines():
        if ": " in line:
            package, path = line.split(": ", 1)
            owners_of.setdefault(path.strip(), set()).add(package.strip())
    return owners_of


def listed_packages(path):
    packages = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        word = line.split("#", 1)[0].strip()
        if word:
            packages.append((number, word))
    return packages


def closure(packages):
    """The listed packages and everything they depend on (Depends and Pre-Depends), recursively."""
    output = run(["apt-cache", "depends", "--recurse", "--no-recommends", "--no-suggests",
                  "--no-conflicts", "--no-breaks", "--no-replaces", "--no-enhances", *packages])
    return {line.strip("<> ").split(":")[0] for line in output.splitlines() if line and not line[0].isspace()}


def package_fields(packages):
    """{package: its apt-cache show record} of the packages the archive knows."""
    records = run(["apt-cache", "show", "--no-all-versions", *packages]).split("\n\n")
    return {m.group(1): record for record in records if (m := re.search(r"^Package: (\S+)$", record, re.M))}


def required_everywhere(packages):
    """The packages every Debian machine has (what debootstrap's minbase installs)."""
    return {name for name, record in package_fields(sorted(packages)).items()
            if re.search(r"^(Priority: required|Essential: yes)$", record, re.M)}


def main():
    here = pathlib.Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=pathlib.Path, default=here, help="the project's root folder")
    parser.add_argument("--packages", type=pathlib.Path, help="the package list "
                        "(default: ROOT/scripts/debian-packages.txt)")
    options = parser.parse_args()
    root = options.root.resolve()
    package_file = options.packages or root / "scripts" / "debian-packages.txt"
    listed = listed_packages(package_file)

    known = package_fields([p for _, p in listed])
    problems = [f"{package_file}:{number}: no package '{package}' in the archive"
                for number, package in listed if package not in known]
    available = closure([p for _, p in listed])

    pyfiles = list(python_files(root))
    own = own_module_names(root, pyfiles)
    deps = python_dependencies(root, pyfiles, own) + cmake_dependencies(root, own) + launch_dependencies(root, own)
    installed = installed_files(p for dep in deps for p in dep.patterns)
    elsewhere = [dep for dep in deps if not providers_of(dep.patterns, installed)]
    in_archive = archive_files([p for dep in elsewhere for p in dep.patterns])
    verdicts = {}
    for dep in deps:
        key = (dep.kind, dep.name)
        if key not in verdicts:
            verdicts[key] = verdict(providers_of(dep.patterns, installed) or providers_of(dep.patterns, in_archive),
                                    available)
        if verdicts[key]:
            problems.append(f"{dep}: {verdicts[key]}")
    for problem in problems:
        print(problem)
    names = {(d.kind, d.name) for d in deps}
    print(f"check_deps: {len(names)} dependencies of {len(pyfiles)} Python files and the CMake and launch "
          f"files checked against {len(listed)} listed packages: {len(problems)} missing")
    return 1 if problems else 0


def verdict(providers, available):
    """None when a package the list brings provides the dependency; what is wrong otherwise."""
    if not providers:
        where = "installed here" if not apt_file_available() else "installed here nor in the archive"
        hint = "" if apt_file_available() else " (install apt-file to ask the archive)"
        return f"no Debian package that provides it is {where}{hint}"
    if providers & available or required_everywhere(providers):
        return None
    return (f"provided by {' or '.join(sorted(providers))}, which the package list neither names "
            f"nor pulls in")


if __name__ == "__main__":
    sys.exit(main())
