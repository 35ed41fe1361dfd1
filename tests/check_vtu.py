#!/usr/bin/env python3
"""modes.vtu is well-formed XML that a generic parser reads, and holds what the README says
(ctest: vtu_well_formed):

- xml.etree parses it; the appended block is base64 (encoding="base64"), each array one stream of
  a UInt64 byte count and the bytes, at the character offset its DataArray names, the arrays
  back to back;
- the field data `eigenvalue` and `frequency_hz` equal eigenvalues.csv, one tuple per mode;
- mode_001 equals modes/mode_001_sheet.csv;
- the closed_wire along the lattice's boundary is a closed loop of line cells through the
  2(nx+ny)-4 boundary nodes, beside the (nx-1)(ny-1) quads.

usage: check_vtu.py CHLADNI SCENARIO WORKDIR
"""
import base64
import csv
import math
import os
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

N = 12  # nodes per side of the fabric_reinforced sheet: small, and not square-symmetric in use
MODES = 4


def run(chladni, scenario, out):
    cmd = [chladni, "run", scenario, "--set", f"n={N}", "--modes", str(MODES), "--figures",
           "none", "--out", out, "-q"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def decode_array(text, offset):
    """The bytes of the array at `offset`, and the offset just past its base64 stream."""
    header = base64.b64decode(text[offset:offset + 12])[:8]
    (size,) = struct.unpack("<Q", header)
    chars = 4 * math.ceil((8 + size) / 3)
    raw = base64.b64decode(text[offset:offset + chars], validate=True)
    assert len(raw) == 8 + size, (len(raw), size)
    return raw[8:], offset + chars


def appended_arrays(root):
    block = root.find("AppendedData")
    assert block is not None and block.get("encoding") == "base64", block.attrib
    text = block.text.strip()
    assert text.startswith("_"), text[:10]
    text = text[1:]
    elements = sorted((e for e in root.iter("DataArray") if e.get("format") == "appended"),
                      key=lambda e: int(e.get("offset")))
    arrays, end = {}, 0
    for e in elements:
        assert int(e.get("offset")) == end, (e.get("Name"), e.get("offset"), end)
        arrays[e.get("Name") or e.get("type")], end = decode_array(text, end)
    assert end == len(text), (end, len(text))
    return arrays


def unpack(raw, fmt_char):
    size = struct.calcsize(fmt_char)
    return list(struct.unpack(f"<{len(raw) // size}{fmt_char}", raw))


def check_field_data(root, out):
    field = {e.get("Name"): [float(v) for v in e.text.split()] for e in root.iter("DataArray")
             if e.get("format") == "ascii"}
    with open(os.path.join(out, "eigenvalues.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == MODES
    assert field["eigenvalue"] == [float(r["eigenvalue"]) for r in rows], field
    assert field["frequency_hz"] == [float(r["frequency_hz"]) for r in rows], field


def check_cells(arrays):
    con = unpack(arrays["connectivity"], "q")
    offsets = unpack(arrays["offsets"], "q")
    types = list(arrays["types"])
    assert types.count(9) == (N - 1) ** 2, types.count(9)
    lines, start = [], 0
    for off, t in zip(offsets, types):
        if t == 3:
            lines.append(tuple(con[start:off]))
        start = off
    ring = 4 * N - 4
    assert len(lines) == ring, len(lines)
    degree = {}
    for a, b in lines:
        for node in (a, b):
            degree[node] = degree.get(node, 0) + 1
            i, j = node % N, node // N  # natural numbering, from 0
            assert i in (0, N - 1) or j in (0, N - 1), f"node {node} is not on the boundary"
    assert len(degree) == ring and set(degree.values()) == {2}, degree


def main():
    chladni, scenario, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "out")
    run(chladni, scenario, out)
    root = ET.parse(os.path.join(out, "modes.vtu")).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    assert int(piece.get("NumberOfPoints")) == N * N
    arrays = appended_arrays(root)
    check_field_data(root, out)
    check_cells(arrays)
    mode = unpack(arrays["mode_001"], "d")
    with open(os.path.join(out, "modes", "mode_001_sheet.csv")) as f:
        grid = [float(v) for row in csv.reader(f) for v in row]
    assert len(mode) == len(grid) and all(
        abs(a - b) <= 1e-9 * max(1.0, abs(b)) for a, b in zip(mode, grid)), "mode_001 differs"
    assert len(unpack(arrays["Float64"], "d")) == 3 * N * N  # the points
    print("modes.vtu: well-formed, base64, field data, wire line cells: ok")


if __name__ == "__main__":
    main()
