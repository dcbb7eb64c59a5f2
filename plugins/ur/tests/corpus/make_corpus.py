#!/usr/bin/env python3
"""Writes the RTDE corpus (controller->client byte streams) and expected.txt.

Each stream is decoded by softafford::ur::decodeControllerStream with the ur driver's output
recipe (id 1: DOUBLE, VECTOR6D, INT32, INT32, UINT32, UINT32). expected.txt lists, per file:
packets data text rejected broken. Re-run after changing a case; the files are committed.
"""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "rtde")


def packet(kind, body):
    return struct.pack(">HB", 3 + len(body), ord(kind)) + body


def state(recipe=1, extra=b"", cut=0):
    body = struct.pack(">B", recipe) + struct.pack(">d", 12.5)
    body += struct.pack(">6d", 0.4, -0.2, 0.3, 0.0, 3.14, 0.0)
    body += struct.pack(">iiII", 7, 1, 1, 2) + extra
    return packet("U", body[: len(body) - cut])


def text(msg=b"hello", src=b"ctrl", level=3, extra=b""):
    return packet("M", bytes([len(msg)]) + msg + bytes([len(src)]) + src + bytes([level]) + extra)


cases = {
    # name: (bytes, packets, data, text, rejected, broken)
    "good_state": (state(), 1, 1, 0, 0, 0),
    "good_states_and_text": (state() + text() + state(), 3, 2, 1, 0, 0),
    "short_data": (state(cut=1), 1, 0, 0, 1, 0),
    "oversized_data": (state(extra=b"\x00"), 1, 0, 0, 1, 0),
    "wrong_recipe": (state(recipe=7), 1, 0, 0, 1, 0),
    "empty_data": (packet("U", b""), 1, 0, 0, 1, 0),
    "size_below_header": (b"\x00\x02\x55\x01\x02", 0, 0, 0, 0, 1),
    "size_zero": (b"\x00\x00\x55", 0, 0, 0, 0, 1),
    "oversized_header": (b"\xff\xff\x55" + b"\x00" * 64, 0, 0, 0, 0, 1),
    "truncated_packet": (state()[:40], 0, 0, 0, 0, 0),
    "header_only_part": (b"\x00", 0, 0, 0, 0, 0),
    "text_length_overrun": (packet("M", b"\xc8abc"), 1, 0, 0, 1, 0),
    "text_trailing_bytes": (text(extra=b"zz"), 1, 0, 0, 1, 0),
    "text_empty": (packet("M", b""), 1, 0, 0, 1, 0),
    "version_short": (packet("v", b"\x00" * 15), 1, 0, 0, 1, 0),
    "version_long": (packet("v", b"\x00" * 17), 1, 0, 0, 1, 0),
    "unknown_type": (packet("B", b"\x01\x02"), 1, 0, 0, 1, 0),
    "setup_empty_entry": (packet("O", b"\x01DOUBLE,,INT32"), 1, 0, 0, 1, 0),
    "setup_nul_in_list": (packet("O", b"\x01DOUBLE\x00,INT32"), 1, 0, 0, 1, 0),
    "setup_no_id": (packet("O", b""), 1, 0, 0, 1, 0),
    "accepted_long": (packet("S", b"\x01\x01"), 1, 0, 0, 1, 0),
    "good_then_broken": (state() + b"\x00\x01\x55", 1, 1, 0, 0, 1),
}

os.makedirs(HERE, exist_ok=True)
with open(os.path.join(HERE, "expected.txt"), "w") as out:
    out.write("# file packets data text rejected broken (see ../make_corpus.py)\n")
    for name, (data, *counts) in sorted(cases.items()):
        with open(os.path.join(HERE, name + ".bin"), "wb") as f:
            f.write(data)
        out.write(" ".join([name + ".bin"] + [str(c) for c in counts]) + "\n")
