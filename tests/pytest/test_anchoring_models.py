"""landmark_anchoring's appearance models are what their generator makes from the city's own
generator (worlds/generate_city.py), and every landmark of the lexicon has one of its class."""
import pathlib
import subprocess

import cv2
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "src" / "landmark_anchoring"
MODELS = PACKAGE / "models"
LEXICON = ROOT / "src" / "ril_interpreter" / "config" / "lexicon.yaml"


def test_committed_models_are_what_the_generator_makes(tmp_path):
    subprocess.run(["/usr/bin/python3", str(PACKAGE / "scripts" / "make_models.py"), "--out-dir", str(tmp_path)],
                   check=True, timeout=300, capture_output=True)
    made = sorted(p.name for p in tmp_path.iterdir())
    committed = sorted(p.name for p in MODELS.iterdir())
    assert made == committed
    for name in made:
        assert (tmp_path / name).read_bytes() == (MODELS / name).read_bytes(), (
            "models/%s differs from what scripts/make_models.py makes: run it again" % name)


def test_every_lexicon_landmark_resolves_to_a_model_of_its_class():
    lexicon = yaml.safe_load(LEXICON.read_text())
    for entry in lexicon["landmarks"]:
        path = MODELS / (entry["appearance"] + ".yml")
        assert path.exists(), "%s: appearance %s has no model" % (entry["name"], entry["appearance"])
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
        assert fs.getNode("name").string() == entry["name"]
        assert fs.getNode("feature_class").string() == entry["class"]
        assert bool(fs.getNode("definite").real()) == bool(entry["definite"])


def test_logo_models_carry_the_generators_logos():
    import sys
    sys.path.insert(0, str(ROOT / "worlds"))
    import generate_city
    for name in generate_city.LOGOS:
        fs = cv2.FileStorage(str(MODELS / (name.lower() + ".yml")), cv2.FILE_STORAGE_READ)
        img = cv2.imread(str(MODELS / fs.getNode("image").string()))
        assert (img == generate_city.LOGOS[name]()).all(), name
        assert int(fs.getNode("dominant_hue").real()) == generate_city.LOGO_HUE[name]
        assert fs.getNode("sift_descriptors").mat().shape[1] == 128
