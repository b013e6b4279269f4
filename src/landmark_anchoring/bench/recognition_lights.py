#!/usr/bin/python3
"""Recognition under other lights and a noisy camera (issue 18): runs the recognition gtest's
measurement (anchoring_recognition_test: every landmark from its street, judged from the
world's geometry) under runs' lights drawn from seeds, exposures and pixel noise, and prints per
feature class the recall, the precision, the largest position error and how many correct
percepts are more than 5 % off, then the worst of each over all conditions against the issue's
targets (precision >= 0.98, recall >= 0.90, position within 5 % of the distance). Not a test: the gtest's own bars (0.95, nominal light) are for the
nominal images; here it is a measuring tool, its pass or fail ignored.

    recognition_lights.py [--test devel/lib/landmark_anchoring/anchoring_recognition_test]
                          [--seeds 1-5] [--exposures 0.8,1.0,1.25] [--noise 2.0]
"""
import argparse
import os
import re
import subprocess
import sys

CLASSES = ("Symbol", "Color", "Shape", "Texture")
ROW = re.compile(r"^\| (Symbol|Color|Shape|Texture) \| (\d+) \| (\d+) \| ([\d.]+) \| (\d+) \| (\d+) \| ([\d.]+) \|"
                 r" [^|]* \| [\d.]+ \| [\d.]+ \| ([\d.]+) \|")


def seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def measure(test, seed, exposure, noise):
    env = dict(os.environ, ANCHORING_LIGHT_SEED=str(seed), ANCHORING_EXPOSURE=str(exposure),
               ANCHORING_PIXEL_NOISE=str(noise))
    out = subprocess.run([test], env=env, capture_output=True, text=True, check=False).stdout
    lines = out.splitlines()
    far = {cls: sum(line.startswith(f"  far [{cls}]") for line in lines) for cls in CLASSES}
    rows = {m.group(1): (float(m.group(4)), float(m.group(7)), float(m.group(8)), far[m.group(1)], int(m.group(6)))
            for m in map(ROW.match, lines) if m}
    if len(rows) != 4:
        sys.exit(f"recognition_lights: no figures from {test} (seed {seed}, exposure {exposure}):\n{out[-2000:]}")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--test", default="devel/lib/landmark_anchoring/anchoring_recognition_test")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--exposures", default="0.8,1.0,1.25")
    ap.add_argument("--noise", type=float, default=2.0)
    a = ap.parse_args()
    worst = {}
    print(f"pixel noise {a.noise} grey levels\n")
    print("| light seed | exposure | class | recall | precision | max position error % | correct percepts > 5 % off |"
          "\n|---|---|---|---|---|---|---|")
    for seed in seeds(a.seeds):
        for exposure in (float(e) for e in a.exposures.split(",")):
            for cls, (recall, precision, error, far, correct) in measure(a.test, seed, exposure, a.noise).items():
                print(f"| {seed} | {exposure:g} | {cls} | {recall:.3f} | {precision:.3f} | {error:.2f} | {far} of {correct} |")
                w = worst.setdefault(cls, [1.0, 1.0, 0.0, 0, 0])
                worst[cls] = [min(w[0], recall), min(w[1], precision), max(w[2], error), w[3] + far, w[4] + correct]
    print("\n| class | worst recall (>= 0.90) | worst precision (>= 0.98) | largest position error % (<= 5) |"
          " correct percepts > 5 % off, all conditions |\n|---|---|---|---|---|")
    for cls, (recall, precision, error, far, correct) in worst.items():
        flag = lambda ok: "" if ok else " (missed)"
        print(f"| {cls} | {recall:.3f}{flag(recall >= 0.90)} | {precision:.3f}{flag(precision >= 0.98)} | "
              f"{error:.2f}{flag(error <= 5)} | {far} of {correct} |")


if __name__ == "__main__":
    main()
