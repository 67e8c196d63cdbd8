#!/usr/bin/env python3
"""Decode and upload cost of base colour textures, per megapixel (docs/performance.md#textures).

    python3 tests/perf/texture_cost.py build/lambert IMAGE.png IMAGE.jpg ... [--runs 7]

For each image (PNG or JPEG) it writes a one-quad glTF that uses it as its base colour texture
next to a copy of the same quad without one, renders both with `render --timings --explain
--size 64x64` RUNS times, interleaved, and prints the medians and ranges of the stages that grow
with the texture: "parse + load" (the file read and the decode) and "upload + pipeline" (the
staging copy, the mipmap blits and, for the textured quad, its pipeline), each minus the
untextured quad's, with the bytes the GPU holds for the texture (from --explain). Run it on an
idle machine and say the load (uptime) with the numbers.

    python3 tests/perf/texture_cost.py build/lambert IMAGE.png --parallel 4 [--runs 7]

measures the parallel decode instead: a file of 4 quads, each with its own copy of the image,
rendered on both CPUs and under `taskset -c 0` (one CPU: lambert's CPU budget follows the
affinity mask, so the images are decoded one after another), interleaved, and prints "parse +
load" of each with the ratio.
"""
import argparse
import base64
import json
import os
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile


def quad(image):
    pos = struct.pack('<12f', -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
    uv = struct.pack('<8f', 0, 1, 1, 1, 1, 0, 0, 0)
    idx = struct.pack('<6H', 0, 1, 2, 0, 2, 3)
    d = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                       {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                       {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
         "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                         {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
         "buffers": [{"byteLength": 92, "uri": "data:application/octet-stream;base64," + base64.b64encode(pos + uv + idx).decode()}],
         "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]}}]}
    if image:
        d["images"] = [{"uri": os.path.basename(image)}]
        d["textures"] = [{"source": 0}]
        d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    return json.dumps(d)


def quads(n):
    """n quads side by side, quad i textured with image i (uri img<i>.png)."""
    d = json.loads(quad("img0.png"))
    d["scenes"] = [{"nodes": list(range(n))}]
    d["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": i}]} for i in range(n)]
    d["nodes"] = [{"mesh": i, "translation": [2.2 * i, 0, 0]} for i in range(n)]
    d["images"] = [{"uri": f"img{i}.png"} for i in range(n)]
    d["textures"] = [{"source": i} for i in range(n)]
    d["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "baseColorTexture": {"index": i}}} for i in range(n)]
    return json.dumps(d)


def parallel(a):
    print(f"uptime: {os.popen('uptime').read().strip()}")
    with tempfile.TemporaryDirectory() as d:
        for i in range(a.parallel):
            shutil.copyfile(a.images[0], os.path.join(d, f"img{i}.png"))
        model = os.path.join(d, "many.gltf")
        open(model, "w").write(quads(a.parallel))
        both, one = [], []
        for _ in range(a.runs):
            both.append(run(a.lambert, model)[0]["parse + load"])
            one.append(run(a.lambert, model, ["taskset", "-c", "0"])[0]["parse + load"])
        mb, mo = statistics.median(both), statistics.median(one)
        print(f"{a.parallel} images of {os.path.basename(a.images[0])}: parse + load on 2 CPUs {mb:.1f} ms "
              f"({min(both):.1f}–{max(both):.1f}), on 1 CPU {mo:.1f} ms ({min(one):.1f}–{max(one):.1f}); "
              f"1 CPU / 2 CPUs = {mo / mb:.2f}")


def run(lambert, model, prefix=()):
    r = subprocess.run([*prefix, lambert, "render", model, "--size", "64x64", "--timings", "--explain", "-o",
                        os.path.join(os.path.dirname(model), "out.png")], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{model}: exit {r.returncode}: {r.stderr}")
    text = r.stdout + r.stderr
    stages = {}
    for m in re.finditer(r"^timings: (.+?)\s+([0-9.]+) ms", text, re.M):
        stages[m.group(1).strip()] = float(m.group(2))
    b = re.search(r"R8G8B8A8_SRGB, (\d+) bytes with mipmaps", text)
    return stages, int(b.group(1)) if b else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lambert")
    ap.add_argument("images", nargs="+")
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--parallel", type=int, default=0, help="N quads, each with its own copy of the first image")
    a = ap.parse_args()
    if a.parallel:
        return parallel(a)
    print(f"uptime: {os.popen('uptime').read().strip()}")
    print("| image | size | file | parse + load − untextured (ms) | per MP | upload + pipeline − untextured (ms) | GPU bytes (mips) |")
    print("|---|---|---|---|---|---|---|")
    for image in a.images:
        with tempfile.TemporaryDirectory() as d:
            shutil.copyfile(image, os.path.join(d, os.path.basename(image)))  # a link would resolve outside the folder
            tex, plain = os.path.join(d, "tex.gltf"), os.path.join(d, "plain.gltf")
            open(tex, "w").write(quad(image))
            open(plain, "w").write(quad(None))
            load, upload, gpu_bytes = [], [], 0
            for _ in range(a.runs):
                t, gpu_bytes = run(a.lambert, tex)
                p, _ = run(a.lambert, plain)
                load.append(t["parse + load"] - p["parse + load"])
                upload.append(t["upload + pipeline"] - p["upload + pipeline"])
            # width x height from the GPU bytes is not unique; read the header instead
            with open(image, "rb") as f:
                head = f.read(1 << 16)
            if head[:8] == b"\x89PNG\r\n\x1a\n":
                w, h = struct.unpack(">II", head[16:24])
            else:
                i = head.find(b"\xff\xc0") if head.find(b"\xff\xc0") >= 0 else head.find(b"\xff\xc2")
                h, w = struct.unpack(">HH", head[i + 5:i + 9])
            mp = w * h / 1e6
            med = statistics.median(load)
            print(f"| {os.path.basename(image)} | {w}x{h} | {os.path.getsize(image) / 1e6:.2f} MB | {med:.1f} ({min(load):.1f}–{max(load):.1f}) "
                  f"| {med / mp:.1f} ms | {statistics.median(upload):.1f} ({min(upload):.1f}–{max(upload):.1f}) | {gpu_bytes:,} |")


if __name__ == "__main__":
    main()
