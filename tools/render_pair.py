#!/usr/bin/env python3
"""Renders a generated pair's STL meshes to a small PNG (the README's
picture), with the standard library only: flat-shaded triangles, a
z-buffer, 2x2 supersampling, zlib for the PNG.

    python3 tools/render_pair.py output/seed001_17x35 docs/src/images/seed001_17x35.png

The folder must hold pinion.stl, gear.stl (binary, `--orient cad`) and
report.json (for the gear's placement in the pair frame).
"""
import json
import math
import struct
import sys
import zlib

W, H, SS = 480, 320, 2


def read_stl(path):
    data = open(path, "rb").read()
    (n,) = struct.unpack_from("<I", data, 80)
    tris = []
    for i in range(n):
        v = struct.unpack_from("<12f", data, 84 + 50 * i)
        tris.append((v[3:6], v[6:9], v[9:12]))
    return tris


def transform(m, p):
    return tuple(m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] for r in range(3))


def main(folder, png):
    report = json.load(open(f"{folder}/report.json"))
    place = report["gear_placement_in_pair_frame"]
    members = [
        (read_stl(f"{folder}/pinion.stl"), None, (0.85, 0.55, 0.25)),
        (read_stl(f"{folder}/gear.stl"), place, (0.45, 0.6, 0.8)),
    ]
    # Camera: looking at the pair from above the mesh point, a little off axis.
    yaw, pitch = math.radians(35), math.radians(30)
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)

    def view(p):
        x, y, z = p
        x1, y1 = cy * x + sy * y, -sy * x + cy * y
        return (x1, cp * y1 - sp * z, sp * y1 + cp * z)  # screen x, y, depth

    light = (0.3, -0.5, 0.8)
    ln = math.sqrt(sum(c * c for c in light))
    light = tuple(c / ln for c in light)
    faces = []
    for tris, m, colour in members:
        for t in tris:
            pts = [view(transform(m, p) if m else p) for p in t]
            faces.append((pts, colour))
    xs = [p[0] for f, _ in faces for p in f]
    ys = [p[1] for f, _ in faces for p in f]
    w, h = W * SS, H * SS
    scale = 0.9 * min(w / (max(xs) - min(xs)), h / (max(ys) - min(ys)))
    ox, oy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    zbuf = [float("-inf")] * (w * h)
    img = [(1.0, 1.0, 1.0)] * (w * h)
    for pts, colour in faces:
        s = [((p[0] - ox) * scale + w / 2, h / 2 - (p[1] - oy) * scale, p[2]) for p in pts]
        (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = s
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if abs(area) < 1e-12:
            continue
        # Normal in view space for the shade (either side lit).
        a = [pts[1][k] - pts[0][k] for k in range(3)]
        b = [pts[2][k] - pts[0][k] for k in range(3)]
        n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        nl = math.sqrt(sum(c * c for c in n)) or 1.0
        shade = 0.25 + 0.75 * abs(sum(n[k] * light[k] for k in range(3)) / nl)
        c = tuple(min(1.0, ch * shade) for ch in colour)
        for py in range(max(0, int(min(y0, y1, y2))), min(h - 1, int(max(y0, y1, y2))) + 1):
            for px in range(max(0, int(min(x0, x1, x2))), min(w - 1, int(max(x0, x1, x2))) + 1):
                qx, qy = px + 0.5, py + 0.5
                l1 = ((x1 - qx) * (y2 - qy) - (x2 - qx) * (y1 - qy)) / area
                l2 = ((x2 - qx) * (y0 - qy) - (x0 - qx) * (y2 - qy)) / area
                l3 = 1.0 - l1 - l2
                if l1 < 0 or l2 < 0 or l3 < 0:
                    continue
                z = l1 * z0 + l2 * z1 + l3 * z2
                i = py * w + px
                if z > zbuf[i]:
                    zbuf[i] = z
                    img[i] = c
    rows = bytearray()
    for y in range(H):
        rows.append(0)
        for x in range(W):
            acc = [0.0, 0.0, 0.0]
            for dy in range(SS):
                for dx in range(SS):
                    p = img[(y * SS + dy) * w + x * SS + dx]
                    for k in range(3):
                        acc[k] += p[k]
            rows.extend(int(255 * a / (SS * SS) + 0.5) for a in acc)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 2, 0, 0, 0))
    out += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    open(png, "wb").write(out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
