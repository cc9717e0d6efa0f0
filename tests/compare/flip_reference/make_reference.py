#!/usr/bin/env python3
"""Makes tests/compare/flip_reference: image pairs and NVIDIA's own LDR-FLIP values for them.

Run by hand, never by the build or the tests (README.md in this folder says how and with which versions):

    python3 -m venv /tmp/flipref
    /tmp/flipref/bin/pip install flip-evaluator==1.7 numpy==2.4.6 pillow==13.0.0 matplotlib==3.11.2
    source scripts/env.sh
    /tmp/flipref/bin/python tests/compare/flip_reference/make_reference.py build/ci/wrinkle

It renders the wrinkle pairs with the wrinkle binary given, draws the synthetic pairs with a fixed seed,
then asks the reference (the `flip` tool of flip-evaluator for the pooled values, its Python API for the
error map) and writes expected.txt.
"""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

import flip_evaluator as flip

HERE = os.path.dirname(os.path.abspath(__file__))
FLIP_TOOL = os.path.join(os.path.dirname(sys.executable), "flip")  # installed beside the venv's python

# name: (`wrinkle render` arguments of the reference, what the test's render adds to them)
RENDERS = {
    "fragment-unnormalised": ("--scene sphere --mode fragment --brdf blinn-phong --size 128x128",
                              "--variant no-fragment-normalize"),
    "vertex-vs-fragment": ("--scene sphere --mode fragment --brdf blinn-phong --size 128x128",
                           "--mode vertex --tessellation 12"),
    "bump-flip-green": ("--scene sphere --mode bump --brdf cook-torrance --texture bricks --size 128x128",
                        "--variant flip-green"),
    "torus-flip-green": ("--scene torus --mode normalmap-tangent --brdf cook-torrance --texture sine --size 160x112",
                         "--variant flip-green"),
    "msaa-edges": ("--scene sphere --mode fragment --size 96x96 --msaa 4", "--msaa 1"),
}


def render(wrinkle, arguments, path):
    subprocess.run([wrinkle, "render", *arguments.split(), "-o", path], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # RGB only: the reference tool reads three channels and drops alpha.
    Image.open(path).convert("RGB").save(path)


def save(array, path):
    Image.fromarray(np.clip(np.rint(array), 0, 255).astype(np.uint8), "RGB").save(path)


def synthetic(rng):
    """name -> (reference, test) arrays, uint8-ready floats."""
    pairs = {}
    sphere = np.asarray(Image.open(os.path.join(HERE, "fragment-unnormalised.ref.png")).convert("RGB"), float)
    pairs["noise"] = (sphere, sphere + rng.integers(-8, 9, sphere.shape))

    # Discs and bars on grey, the test shifted one pixel right: pure edge differences.
    h, w = 150, 200
    yy, xx = np.mgrid[0:h, 0:w]
    def shapes(dx):
        img = np.full((h, w, 3), 96.0)
        img[(xx - 60 - dx) ** 2 + (yy - 70) ** 2 < 35 ** 2] = (230, 40, 40)
        img[(xx - 140 - dx) ** 2 + (yy - 80) ** 2 < 22 ** 2] = (250, 250, 250)
        img[(yy > 120) & (yy < 128) & (xx > 20 + dx) & (xx < 180 + dx)] = (10, 10, 10)
        img[(xx > 170 + dx) & (xx < 176 + dx) & (yy > 10) & (yy < 60)] = (40, 200, 60)
        return img
    pairs["edge-shift"] = (shapes(0), shapes(1))

    # A smooth colour field against its channels rotated toward a hue shift and lightened.
    h, w = 192, 256
    yy, xx = np.mgrid[0:h, 0:w] / np.array([h, w])[:, None, None]
    field = np.stack([255 * xx, 255 * yy, 255 * (1 - xx) * (1 - yy) + 40 * np.sin(12 * xx)], -1)
    shifted = np.stack([0.85 * field[..., 0] + 0.15 * field[..., 1], 0.9 * field[..., 1] + 0.1 * field[..., 2],
                        field[..., 2] + 18], -1)
    pairs["colour-shift"] = (field, shifted)

    # Saturated blocks (the corners of the gamut) against the same blocks with colours swapped.
    blocks = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255), (0, 0, 0), (255, 255, 0), (0, 255, 255),
              (255, 0, 255)]
    def tiles(order):
        img = np.zeros((64, 64, 3))
        for i, colour in enumerate(order):
            img[(i // 4) * 32:(i // 4 + 1) * 32, (i % 4) * 16:(i % 4 + 1) * 16] = colour
        return img
    pairs["primaries"] = (tiles(blocks), tiles(blocks[1:] + blocks[:1]))

    # Smaller than the filters (radius 10): every tap reads a repeated edge pixel.
    tiny = rng.integers(0, 256, (7, 9, 3)).astype(float)
    pairs["tiny"] = (tiny, tiny[:, ::-1])
    pairs["identical"] = (sphere, sphere)
    return pairs


def pooled(reference, test, ppd):
    """The reference tool's -txt report: mean, weighted median and quartiles, min, max."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([FLIP_TOOL, "-r", reference, "-t", test, "-ppd", repr(ppd), "-d", out, "-b", "pair", "-txt",
                        "-v", "0"], check=True, stdout=subprocess.DEVNULL)
        text = open(os.path.join(out, "pair.txt")).read()
    values = {}
    for line in text.splitlines():
        if ":" in line:
            key, value = line.split(":", 1)
            values[key.strip().lower()] = float(value)
    return values


def spots(error_map):
    """Error-map values at the worst pixel, the centre and a corner, and at the 90th-percentile pixel."""
    h, w = error_map.shape
    worst = np.unravel_index(np.argmax(error_map), error_map.shape)
    flat = error_map.ravel()
    p90 = np.unravel_index(np.argsort(flat, kind="stable")[int(0.9 * (flat.size - 1))], error_map.shape)
    points = [worst, (h // 2, w // 2), (0, w - 1), p90]
    return [(int(x), int(y), float(error_map[y, x])) for y, x in points]


def magma_table():
    """The 8-bit magma table of src/compare/magma.cpp, as the reference writes its PNGs."""
    from matplotlib._cm_listed import _magma_data
    return [tuple(int(np.float32(255.0) * np.float32(c) + np.float32(0.5)) for c in rgb) for rgb in _magma_data]


def main():
    wrinkle = sys.argv[1]
    names = []
    for name, (args, change) in RENDERS.items():
        render(wrinkle, args, os.path.join(HERE, name + ".ref.png"))
        render(wrinkle, args + " " + change, os.path.join(HERE, name + ".test.png"))
        names.append(name)
    for name, (a, b) in synthetic(np.random.default_rng(20200707)).items():
        save(a, os.path.join(HERE, name + ".ref.png"))
        save(b, os.path.join(HERE, name + ".test.png"))
        names.append(name)

    ppd = 67.02064514160156  # the reference's default, float(0.7 * (3840 / 0.7) * (pi / 180)) in float
    lines = ["# NVIDIA's LDR-FLIP (flip-evaluator %s) on the pairs in this folder; made by make_reference.py." %
             "1.7",
             "# pair NAME mean weighted_median weighted_q1 weighted_q3 min max   (the flip tool's -txt report)",
             "# spot NAME X Y ERROR                                              (its error map, Python API)"]
    for name in names:
        ref, test = (os.path.join(HERE, name + suffix) for suffix in (".ref.png", ".test.png"))
        v = pooled(ref, test, ppd)
        error_map, mean, params = flip.evaluate(ref, test, "LDR", applyMagma=False)
        assert abs(params["ppd"] - ppd) < 1e-4, params
        assert abs(mean - v["mean"]) < 1e-6, (name, mean, v["mean"])
        lines.append("pair %s %.6f %.6f %.6f %.6f %.6f %.6f" % (
            name, v["mean"], v["weighted median"], v["1st weighted quartile"], v["3rd weighted quartile"],
            v["min"], v["max"]))
        for x, y, e in spots(error_map[..., 0]):
            lines.append("spot %s %d %d %.6f" % (name, x, y, e))
    # The magma picture the tool writes for one pair, to compare ours with pixel by pixel.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([FLIP_TOOL, "-r", os.path.join(HERE, "edge-shift.ref.png"), "-t",
                        os.path.join(HERE, "edge-shift.test.png"), "-d", out, "-b", "magma", "-v", "0"], check=True, stdout=subprocess.DEVNULL)
        shutil.move(os.path.join(out, "magma.png"), os.path.join(HERE, "edge-shift.flip-magma.png"))
    open(os.path.join(HERE, "expected.txt"), "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
