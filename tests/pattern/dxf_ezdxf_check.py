#!/usr/bin/env python3
"""Toile's DXF-AAMA against an independent reader and writer (ezdxf).

1. Every built-in sample garment, written by `toile pattern convert` as DXF,
   is read with ezdxf: it audits clean, and each block's layer-1 boundary,
   piece name, size and grain line are the pattern JSON's (mm = 10 x cm).
2. A pattern written by ezdxf (a piece of open boundary segments, notches, a
   grain line, two sizes) is read by `toile pattern info --json`: its
   pieces' areas and sizes are the ones computed here.

usage: dxf_ezdxf_check.py TOILE_CLI GARMENTS_DIR WORK_DIR
"""
import json
import math
import pathlib
import subprocess
import sys

import ezdxf


def area(points):
    return 0.5 * sum(points[i][0] * points[(i + 1) % len(points)][1] -
                     points[(i + 1) % len(points)][0] * points[i][1]
                     for i in range(len(points)))


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def check_written(toile, garment_json, work):
    dxf_path = work / (garment_json.stem + ".dxf")
    subprocess.run([toile, "pattern", "convert", str(garment_json), str(dxf_path)], check=True,
                   capture_output=True)
    doc = ezdxf.readfile(str(dxf_path))
    auditor = doc.audit()
    if auditor.has_errors:
        fail(f"{dxf_path}: ezdxf's audit found {len(auditor.errors)} error(s)")
    garment = json.loads(garment_json.read_text())["garments"][0]
    blocks = {}
    for block in doc.blocks:
        if block.name.startswith("*"):
            continue
        texts = [e.dxf.text for e in block if e.dxftype() == "TEXT"]
        name = next(t.split(":", 1)[1].strip() for t in texts if t.startswith("Piece Name:"))
        boundary = [e for e in block if e.dxftype() == "POLYLINE" and e.dxf.layer == "1"]
        grain = [e for e in block if e.dxftype() == "LINE" and e.dxf.layer == "7"]
        if len(boundary) != 1 or not boundary[0].is_closed or len(grain) != 1:
            fail(f"{dxf_path}: block {block.name}: expected one closed boundary and a grain line")
        points = [(v.dxf.location.x / 10, v.dxf.location.y / 10) for v in boundary[0].vertices]
        g = grain[0]
        blocks[name] = (points, g.dxf.end - g.dxf.start)
    inserted = {e.dxf.name for e in doc.modelspace() if e.dxftype() == "INSERT"}
    if len(inserted) != len(blocks):
        fail(f"{dxf_path}: {len(inserted)} INSERTs for {len(blocks)} blocks")
    for piece in garment["pieces"]:
        if piece["name"] not in blocks:
            fail(f"{dxf_path}: no block for piece {piece['name']}")
        points, grain = blocks[piece["name"]]
        if len(points) != len(piece["outline"]):
            fail(f"{piece['name']}: {len(points)} boundary points, the pattern has "
                 f"{len(piece['outline'])}")
        worst = max(math.dist(p, q) for p, q in zip(points, piece["outline"]))
        if worst > 1e-9:
            fail(f"{piece['name']}: a boundary point {worst} cm from the pattern's")
        angle = math.degrees(math.atan2(-grain.x, grain.y))
        if abs(angle - piece.get("grain_deg", 0.0)) > 1e-9:
            fail(f"{piece['name']}: grain {angle} degrees, the pattern's {piece['grain_deg']}")
    print(f"ok: {dxf_path.name}: {len(blocks)} pieces as the pattern has them")


def check_read(toile, work):
    """A two-size style written by ezdxf, read by Toile."""
    doc = ezdxf.new("R12")
    expected = {}
    for size, scale in (("S", 0.95), ("M", 1.0)):
        block = doc.blocks.new(name=f"FRONT_{size}")
        w, h = 450 * scale, 620 * scale  # mm
        block.add_text("Piece Name: FRONT", dxfattribs={"layer": "1"})
        block.add_text(f"Size: {size}", dxfattribs={"layer": "1"})
        block.add_text("Quantity: 1,1", dxfattribs={"layer": "1"})
        # The boundary in three open segments, as Gerber writes it, one reversed.
        block.add_polyline2d([(0, 0), (w, 0), (w, h)], dxfattribs={"layer": "1"})
        block.add_polyline2d([(0, h), (w / 2, h + 20), (w, h)], dxfattribs={"layer": "1"})
        block.add_polyline2d([(0, h), (0, 0)], dxfattribs={"layer": "1"})
        for corner in ((0, 0), (w, 0), (w, h), (0, h)):
            block.add_point(corner, dxfattribs={"layer": "2"})
        block.add_point((w, h / 2), dxfattribs={"layer": "4"})
        block.add_line((w / 2, 100), (w / 2, 400), dxfattribs={"layer": "7"})
        doc.modelspace().add_blockref(block.name, (0, 0))
        outline = [(0, 0), (w, 0), (w, h), (w / 2, h + 20), (0, h)]
        expected[size] = area([(x / 10, y / 10) for x, y in outline])
    for text in ("Style Name: EZ", "Sample Size: M", "Units: METRIC"):
        doc.modelspace().add_text(text)
    path = work / "ezdxf_written.dxf"
    doc.saveas(str(path))
    for size, want in expected.items():
        out = subprocess.run([toile, "pattern", "info", str(path), "--size", size, "--json"],
                             check=True, capture_output=True, text=True).stdout
        info = json.loads(out)
        if info["sizes"] != ["S", "M"] or info["size"] != size:
            fail(f"{path}: sizes {info['sizes']}, shown {info['size']}")
        piece = info["pieces"][0]
        if abs(piece["area_cm2"] - want) > 1e-6 or piece["notches"] != 1 \
                or piece["quantity_mirrored"] != 1:
            fail(f"{path} size {size}: {piece}, expected area {want} cm2, 1 notch, 1 mirrored")
    print(f"ok: {path.name}: both sizes read as ezdxf wrote them")


def main():
    toile, garments, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    for garment_json in sorted(garments.glob("*.json")):
        check_written(toile, garment_json, work)
    check_read(toile, work)


if __name__ == "__main__":
    main()
