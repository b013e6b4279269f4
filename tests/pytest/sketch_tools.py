"""Where the workspace's built tools are: the sourced devel space first (CMAKE_PREFIX_PATH),
then the repository's own devel/."""
import os
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def tool(name, package="ril_interpreter"):
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        candidate = pathlib.Path(prefix) / "lib" / package / name
        if prefix and candidate.is_file() and os.access(candidate, os.X_OK):
            return candidate
    return ROOT / "devel" / "lib" / package / name
