"""The humanoid's URDF: valid for urdfdom's own checker and in step with its generator."""
import pathlib
import subprocess

URDF_DIR = pathlib.Path(__file__).resolve().parents[2] / "src" / "ode_humanoid_sim" / "urdf"


def test_check_urdf_accepts_the_humanoid():
    result = subprocess.run(["check_urdf", str(URDF_DIR / "humanoid.urdf")], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "robot name is: ril_humanoid" in result.stdout
    for frame in ("base_link", "l_sole", "r_sole", "gaze", "stereo_left_optical_frame"):
        assert frame in result.stdout


def test_committed_urdf_is_what_the_generator_writes():
    generated = subprocess.run(["/usr/bin/python3", str(URDF_DIR / "make_humanoid.py")],
                               capture_output=True, text=True, check=True, timeout=60).stdout
    assert generated == (URDF_DIR / "humanoid.urdf").read_text()
