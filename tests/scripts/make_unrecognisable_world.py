#!/usr/bin/python3
"""Writes a copy of the miniature city with one definite landmark made unrecognisable: the
texture of its identifying facade (the visual its <ril:landmark facade="..."> names) replaced
by an ordinary Building facade texture, with that texture's material colour. Nothing else
changes, byte for byte (tests/pytest/test_make_unrecognisable_world.py holds that).

    tests/scripts/make_unrecognisable_world.py --landmark BurgerKing --out /tmp/run/city.world
        [--texture facade_3] [--world worlds/miniature_city.world]

Issue 7's acceptance run "a definite landmark made unrecognisable (its texture swapped)": the
route's metadata names the landmark (tests/data/routes/station_to_lidl.yaml, `unrecognisable`).
The world's textures are paths relative to the world file, so when the copy is written to
another folder a `textures` symlink to the original textures folder is made next to it.
"""
import argparse
import os
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent
WORLD = HERE.parents[1] / "worlds" / "miniature_city.world"

MODEL = re.compile(r'^    <model name="[^"]*">\n.*?^    </model>\n', re.M | re.S)
MATERIAL = re.compile(r"(<material><ambient>)([^<]*)(</ambient><diffuse>)([^<]*)(</diffuse>)")
ALBEDO = re.compile(r"(<albedo_map>)([^<]*)(</albedo_map>)")


def material_of(world_text, texture):
    """(ambient, diffuse) of an ordinary building whose body uses textures/TEXTURE.png."""
    for m in MODEL.finditer(world_text):
        block = m.group(0)
        if 'name="Building"' not in block:
            continue
        vis = re.search(r'<visual name="body">.*?</visual>', block, re.S).group(0)
        alb = ALBEDO.search(vis)
        if alb and alb.group(2) == "textures/%s.png" % texture:
            mat = MATERIAL.search(vis)
            return mat.group(2), mat.group(4)
    raise SystemExit("make_unrecognisable_world: no ordinary building uses textures/%s.png" % texture)


def swap(world_text, landmark, texture):
    """The world text with LANDMARK's facade showing TEXTURE; raises SystemExit on a bad name."""
    ambient, diffuse = material_of(world_text, texture)
    for m in MODEL.finditer(world_text):
        block = m.group(0)
        meta = re.search(r'<ril:landmark name="%s" [^>]*definite="true"[^>]*facade="([^"]+)"'
                         % re.escape(landmark), block)
        if not meta:
            continue
        facade = meta.group(1)
        vis = re.search(r'<visual name="%s">.*?</visual>' % re.escape(facade), block, re.S)
        if not vis or not ALBEDO.search(vis.group(0)):
            raise SystemExit("make_unrecognisable_world: %s's facade visual %r has no texture"
                             % (landmark, facade))
        new_vis = MATERIAL.sub(lambda g: g.group(1) + ambient + g.group(3) + diffuse + g.group(5),
                               vis.group(0), count=1)
        new_vis = ALBEDO.sub(lambda g: g.group(1) + "textures/%s.png" % texture + g.group(3),
                             new_vis, count=1)
        new_block = block[:vis.start()] + new_vis + block[vis.end():]
        return world_text[:m.start()] + new_block + world_text[m.end():]
    raise SystemExit("make_unrecognisable_world: no definite landmark %r in the world" % landmark)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--landmark", required=True, help="a definite landmark, e.g. BurgerKing")
    ap.add_argument("--texture", default="facade_3",
                    help="an ordinary Building facade texture of worlds/textures (default facade_3)")
    ap.add_argument("--world", type=pathlib.Path, default=WORLD)
    ap.add_argument("--out", type=pathlib.Path, required=True, help="the world file to write")
    args = ap.parse_args(argv)
    text = swap(args.world.read_text(), args.landmark, args.texture)
    out = args.out.resolve()
    if out == args.world.resolve():
        raise SystemExit("make_unrecognisable_world: will not overwrite the original world")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    src_tex = args.world.resolve().parent / "textures"
    dst_tex = out.parent / "textures"
    if dst_tex.resolve() != src_tex.resolve():
        if dst_tex.is_symlink() or dst_tex.exists():
            raise SystemExit("make_unrecognisable_world: %s exists and is not %s" % (dst_tex, src_tex))
        os.symlink(str(src_tex), str(dst_tex))
    return 0


if __name__ == "__main__":
    sys.exit(main())
