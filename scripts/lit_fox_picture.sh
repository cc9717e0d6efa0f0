#!/usr/bin/env bash
# Makes docs/fox-lit.png, the README's real model lit by its own lights: the Khronos sample Fox (model CC0
# PixelMannen; rig and animation CC BY 4.0 tomkranis; glTF conversion CC BY 4.0 @AsoboStudio, @scurest) from
# ../shared/assets/Khronos_Fox, placed under three KHR_lights_punctual lights by a glTF file written here: the
# Fox's own JSON with a warm spot key, a cool point fill and a directional rim added as nodes, its buffer and
# texture linked beside it (glTF uris stay inside the file's folder). Usage: scripts/lit_fox_picture.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
build="${1:-build/release}"
wrinkle="${WRINKLE:-$build/wrinkle}"
fox="$(cd ../shared/assets/Khronos_Fox && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
ln -s "$fox/Fox.bin" "$scratch/Fox.bin"
ln -s "$fox/Texture.png" "$scratch/Texture.png"
python3 - "$fox/Fox.gltf" "$scratch/fox-lit.gltf" <<'PY'
import json, math, sys
doc = json.load(open(sys.argv[1]))

def look(frm, at):  # the node rotation turning a light's -Z toward `at` (quaternion x, y, z, w)
    d = [a - f for a, f in zip(at, frm)]
    n = math.sqrt(sum(c * c for c in d)); d = [c / n for c in d]
    axis = [-d[1], d[0], 0.0]  # cross((0, 0, -1), d)
    s = math.sqrt(sum(c * c for c in axis)); angle = math.acos(max(-1.0, min(1.0, -d[2])))
    if s < 1e-9: return [0.0, 0.0, 0.0, 1.0]
    h = math.sin(angle / 2) / s
    return [axis[0] * h, axis[1] * h, axis[2] * h, math.cos(angle / 2)]

target = [0.0, 40.0, 0.0]
lights = [
    ({"type": "spot", "color": [1.0, 0.85, 0.7], "intensity": 160000.0,
      "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.6}}, [140.0, 160.0, 170.0]),
    ({"type": "point", "color": [0.55, 0.7, 1.0], "intensity": 40000.0}, [-170.0, 70.0, 90.0]),
    ({"type": "directional", "color": [1.0, 0.95, 0.9], "intensity": 1.5}, [-60.0, 120.0, -200.0]),
]
doc.setdefault("extensions", {})["KHR_lights_punctual"] = {"lights": [l for l, _ in lights]}
doc.setdefault("extensionsUsed", []).append("KHR_lights_punctual")
scene = doc["scenes"][doc.get("scene", 0)]
for i, (_, at) in enumerate(lights):
    doc["nodes"].append({"name": "light %d" % i, "translation": at, "rotation": look(at, target),
                         "extensions": {"KHR_lights_punctual": {"light": i}}})
    scene["nodes"].append(len(doc["nodes"]) - 1)
json.dump(doc, open(sys.argv[2], "w"))
PY
"$wrinkle" render --scene "$scratch/fox-lit.gltf" --mode fragment --size 480x320 --eye 105,55,135 \
  --target 0,32,0 -o docs/fox-lit.png
echo "wrote docs/fox-lit.png ($(stat -c %s docs/fox-lit.png) bytes)"
