"""scripts/check_deps.py, the check that scripts/debian-packages.txt installs what the project
uses: on small projects of its own (a Python file, a CMakeLists.txt) against package lists
that do and do not bring the provider, and on this project. Which package provides what is
asked of this machine (dpkg -S) and of the archive (apt-cache), as the check itself does.
"""
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHECK = ROOT / "scripts" / "check_deps.py"


def check(root, packages):
    listing = root / "packages.txt"
    listing.write_text("# the list\n" + "".join(p + "\n" for p in packages))
    return subprocess.run([sys.executable, str(CHECK), "--root", str(root), "--packages", str(listing)],
                          capture_output=True, text=True, timeout=300, check=False)


def project(tmp_path, files):
    root = tmp_path / "project"
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


def test_an_import_the_listed_packages_provide_passes(tmp_path):
    root = project(tmp_path, {"tool.py": "import json\nimport yaml\n"})
    run = check(root, ["python3-yaml"])
    assert run.returncode == 0, run.stdout + run.stderr
    assert "0 missing" in run.stdout


def test_an_import_no_listed_package_provides_fails_with_the_provider(tmp_path):
    root = project(tmp_path, {"nodes/tool.py": "import os\n\ndef f():\n    import yaml\n"})
    run = check(root, ["python3-numpy"])  # numpy's dependencies do not bring yaml
    assert run.returncode == 1
    assert "nodes/tool.py:4: import yaml: provided by python3-yaml" in run.stdout


def test_a_script_without_suffix_is_read_by_its_python_first_line(tmp_path):
    root = project(tmp_path, {"scripts/node": "#!/usr/bin/python3\nfrom yaml import safe_load\n"})
    assert "scripts/node:2: import yaml" in check(root, ["python3-numpy"]).stdout


def test_a_module_no_package_provides_fails(tmp_path):
    root = project(tmp_path, {"tool.py": "import no_such_module_of_any_package\n"})
    run = check(root, ["python3-yaml"])
    assert run.returncode == 1
    assert "import no_such_module_of_any_package: no Debian package" in run.stdout


def test_the_projects_own_modules_are_not_dependencies(tmp_path):
    root = project(tmp_path, {"lib/helper.py": "X = 1\n", "tool.py": "import helper\nfrom pkg import mod\n",
                              "pkg/__init__.py": "", "pkg/mod.py": ""})
    assert check(root, ["python3-yaml"]).returncode == 0


@pytest.mark.parametrize("listed, ok", [(["liboctomap-dev"], True), (["python3-yaml"], False)])
def test_a_cmake_find_package_needs_its_config_files_package(tmp_path, listed, ok):
    root = project(tmp_path, {"CMakeLists.txt": "set(DEPS octomap)\nfind_package(${DEPS} REQUIRED)\n"})
    run = check(root, listed)
    assert (run.returncode == 0) == ok, run.stdout
    if not ok:
        assert "CMakeLists.txt:2: find_package octomap: provided by liboctomap-dev" in run.stdout


def test_a_listed_package_the_archive_lacks_is_named(tmp_path):
    root = project(tmp_path, {"tool.py": "import json\n"})
    run = check(root, ["python3-yaml", "no-such-package-xyz"])
    assert run.returncode == 1
    assert "packages.txt:3: no package 'no-such-package-xyz' in the archive" in run.stdout


def test_this_project_lists_everything_it_uses():
    run = subprocess.run([sys.executable, str(CHECK)], capture_output=True, text=True, timeout=300, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
