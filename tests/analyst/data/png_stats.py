#!/usr/bin/env python3
"""Pixel statistics of a PNG screenshot, with only the standard library (zlib).

usage: png_stats.py IMAGE.png OUT.json [x0 y0 x1 y1]
Writes {"width", "height", "non_white": fraction of pixels not near-white, "colours": distinct
colours (6 bits per channel), "saturated": fraction of pixels in the box (default: whole image)
whose max - min channel > 60, i.e. coloured rather than grey/black text}.
Handles 8-bit RGB and RGBA, non-interlaced (what Chromium writes).
"""
import json
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, inter = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and inter == 0, "unsupported PNG"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def main():
    w, h, bpp, rows = read_png(sys.argv[1])
    box = [int(v) for v in sys.argv[3:7]] if len(sys.argv) >= 7 else [0, 0, w, h]
    non_white = sat = inbox = 0
    colours = set()
    for y in range(h):
        r = rows[y]
        for x in range(w):
            p = r[x * bpp:x * bpp + 3]
            if min(p) < 235:
                non_white += 1
            colours.add((p[0] >> 2, p[1] >> 2, p[2] >> 2))
            if box[0] <= x < box[2] and box[1] <= y < box[3]:
                inbox += 1
                if max(p) - min(p) > 60:
                    sat += 1
    with open(sys.argv[2], "w") as f:
        json.dump({"width": w, "height": h, "non_white": non_white / (w * h),
                   "colours": len(colours), "saturated": sat / max(1, inbox)}, f)


if __name__ == "__main__":
    main()
