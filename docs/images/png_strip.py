#!/usr/bin/env python3
"""Put 8-bit RGB PNGs side by side, each enlarged by an integer factor (nearest
neighbour, so the camera's 64x64 pixels stay visible), with a white gap between them.
Standard library only.

    python3 docs/images/png_strip.py OUT.png SCALE IN1.png [IN2.png ...]
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour != 2 or interlace != 0:
                sys.exit(f"{path}: only 8-bit RGB, non-interlaced PNGs are supported")
        elif kind == b"IDAT":
            idat += body
    raw, bpp, stride = zlib.decompress(idat), 3, width * 3
    rows, prev = [], bytearray(stride)
    for r in range(height):
        ftype = raw[r * (stride + 1)]
        line = bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 0xFF
            elif ftype == 2:
                line[i] = (line[i] + b) & 0xFF
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\x00" + row for row in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, scale, inputs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    images = [read_png(p) for p in inputs]
    gap = 8
    height = max(h for _, h, _ in images) * scale
    width = sum(w for w, _, _ in images) * scale + gap * (len(images) - 1)
    out_rows = []
    for y in range(height):
        row = bytearray()
        for n, (w, h, rows) in enumerate(images):
            if n:
                row += b"\xff" * (3 * gap)
            src_y = y // scale
            src = rows[src_y] if src_y < h else b"\xff" * (3 * w)
            for x in range(w):
                row += src[3 * x:3 * x + 3] * scale
        out_rows.append(bytes(row))
    write_png(out, width, height, out_rows)


if __name__ == "__main__":
    main()
