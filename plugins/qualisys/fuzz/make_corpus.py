#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_qtm_packet (QTM RT, little-endian; protocols.md section 1):
a Data packet with 3D and 3DNoLabels components, one with an occluded (NaN) marker, an Event,
a Command and a GetParameters 3D reply. Re-run after changing a case; the files are committed.
"""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def packet(kind, body):
    return struct.pack("<II", 8 + len(body), kind) + body


def component(kind, markers, ids=False):
    body = struct.pack("<IHH", len(markers), 0, 0)
    for i, m in enumerate(markers):
        body += struct.pack("<fff", *m) + (struct.pack("<I", i + 1) if ids else b"")
    return struct.pack("<II", 8 + len(body), kind) + body


def data(components, frame=7, timestamp=70000):
    body = struct.pack("<qII", timestamp, frame, len(components)) + b"".join(components)
    return packet(3, body)


nan = float("nan")
xml = (b"<QTM_Parameters_Ver_1.28><The_3D><AxisUpwards>+Z</AxisUpwards><Labels>2</Labels>"
       b"<Label><Name>left</Name><RGBColor>255</RGBColor></Label>"
       b"<Label><Name>right</Name><RGBColor>0</RGBColor></Label></The_3D>"
       b"</QTM_Parameters_Ver_1.28>\0")
cases = {
    "data_3d.bin": data([component(1, [(10.0, 20.0, 30.0), (40.0, 50.0, 60.0)])]),
    "data_3d_occluded.bin": data([component(1, [(nan, nan, nan), (1.0, 2.0, 3.0)])]),
    "data_nolabels_then_3d.bin": data([component(2, [(1.0, 2.0, 3.0)], ids=True),
                                       component(1, [(4.0, 5.0, 6.0)])]),
    "event.bin": packet(6, bytes([3])),
    "command.bin": packet(1, b"QTM RT Interface connected\0"),
    "parameters_3d.bin": packet(2, xml),
    "labels.xml": xml[:-1],
}
os.makedirs(HERE, exist_ok=True)
for name, content in cases.items():
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(content)
