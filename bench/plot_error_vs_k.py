#!/usr/bin/env python3
"""Error against k as a PNG, with nothing but the standard library.

Input (stdin or a file): lines "k hausdorff rms" (relative to the diagonal),
as `autok_report --curve mesh:kmax:types` prints them. Draws the Hausdorff
(blue) and RMS (orange) errors in percent of the diagonal on a log scale,
dashed grey lines at the tolerances given with --tolerance, and marks given
with --mark k (the picks of -k auto). Axis numbers in a 3x5 pixel font.

Usage: plot_error_vs_k.py CURVE.txt OUT.png [--tolerance 0.005 ...] [--mark K ...] [--title TEXT]
"""
import math
import struct
import sys
import zlib

W, H = 720, 440
L, R, T, B = 70, 20, 30, 50  # margins

FONT = {  # 3x5, rows top to bottom
    "0": ["111", "101", "101", "101", "111"], "1": ["010", "110", "010", "010", "111"],
    "2": ["111", "001", "111", "100", "111"], "3": ["111", "001", "111", "001", "111"],
    "4": ["101", "101", "111", "001", "001"], "5": ["111", "100", "111", "001", "111"],
    "6": ["111", "100", "111", "101", "111"], "7": ["111", "001", "010", "010", "010"],
    "8": ["111", "101", "111", "101", "111"], "9": ["111", "101", "111", "001", "111"],
    ".": ["000", "000", "000", "000", "010"], "%": ["100", "001", "010", "100", "001"],
    "k": ["100", "101", "110", "101", "101"], "=": ["000", "111", "000", "111", "000"],
    " ": ["000", "000", "000", "000", "000"], "T": ["111", "010", "010", "010", "010"],
    "H": ["101", "101", "111", "101", "101"], "R": ["110", "101", "110", "101", "101"],
    "M": ["101", "111", "111", "101", "101"], "S": ["111", "100", "111", "001", "111"],
    "a": ["000", "011", "101", "101", "011"], "u": ["000", "101", "101", "101", "111"],
    "t": ["010", "111", "010", "010", "011"], "o": ["000", "111", "101", "101", "111"],
    "-": ["000", "000", "111", "000", "000"], ":": ["000", "010", "000", "010", "000"],
    "A": ["010", "101", "111", "101", "101"], "D": ["110", "101", "101", "101", "110"],
    "F": ["111", "100", "110", "100", "100"], "O": ["111", "101", "101", "101", "111"],
    "N": ["101", "111", "111", "111", "101"], "I": ["111", "010", "010", "010", "111"],
    "E": ["111", "100", "110", "100", "111"], "L": ["100", "100", "100", "100", "111"],
    "P": ["110", "101", "110", "100", "100"], "C": ["111", "100", "100", "100", "111"],
    "K": ["101", "101", "110", "101", "101"], "U": ["101", "101", "101", "101", "111"],
    "B": ["110", "101", "110", "101", "110"], "Y": ["101", "101", "010", "010", "010"],
    "G": ["111", "100", "101", "101", "111"], "W": ["101", "101", "111", "111", "101"],
    "V": ["101", "101", "101", "101", "010"], "X": ["101", "101", "010", "101", "101"],
    "(": ["010", "100", "100", "100", "010"], ")": ["010", "001", "001", "001", "010"],
    ",": ["000", "000", "000", "010", "100"], "/": ["001", "001", "010", "100", "100"],
}


class Canvas:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.px = bytearray(b"\xff" * (w * h * 3))

    def set(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            i = 3 * (y * self.w + x)
            self.px[i:i + 3] = bytes(c)

    def line(self, x0, y0, x1, y1, c, width=1, dash=0):
        n = max(abs(x1 - x0), abs(y1 - y0), 1)
        for i in range(int(n) + 1):
            if dash and (i // dash) % 2:
                continue
            x, y = x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n
            for dx in range(-(width // 2), width - width // 2):
                for dy in range(-(width // 2), width - width // 2):
                    self.set(int(round(x)) + dx, int(round(y)) + dy, c)

    def text(self, x, y, s, c=(0, 0, 0), scale=2):
        for ch in s:
            glyph = FONT.get(ch, FONT[" "])
            for r, row in enumerate(glyph):
                for q, bit in enumerate(row):
                    if bit == "1":
                        for a in range(scale):
                            for b in range(scale):
                                self.set(x + q * scale + a, y + r * scale + b, c)
            x += 4 * scale

    def png(self):
        raw = b"".join(b"\x00" + bytes(self.px[3 * y * self.w:3 * (y + 1) * self.w]) for y in range(self.h))

        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    args = sys.argv[1:]
    tolerances, marks, title = [], [], ""
    pos = []
    i = 0
    while i < len(args):
        if args[i] == "--tolerance":
            tolerances.append(float(args[i + 1])); i += 2
        elif args[i] == "--mark":
            marks.append(int(args[i + 1])); i += 2
        elif args[i] == "--title":
            title = args[i + 1]; i += 2
        else:
            pos.append(args[i]); i += 1
    src, out = pos
    rows = [tuple(map(float, line.split())) for line in open(src) if line.strip()]
    ks = [r[0] for r in rows]
    values = [100 * v for r in rows for v in r[1:] if v > 0] + [100 * t for t in tolerances]
    lo, hi = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    kmin, kmax = min(ks), max(ks)
    c = Canvas(W, H)
    X = lambda k: L + (k - kmin) / max(1, kmax - kmin) * (W - L - R)
    Y = lambda p: T + (hi - math.log10(p)) / max(1, hi - lo) * (H - T - B)
    for e in range(lo, hi + 1):  # decades
        y = Y(10 ** e)
        c.line(L, y, W - R, y, (225, 225, 225))
        label = ("%g" % (10 ** e)) + "%"
        c.text(L - 8 - 8 * len(label), int(y) - 5, label)
    step = max(1, int(round((kmax - kmin) / 10 / 5)) * 5) if kmax - kmin > 20 else 2
    k = int(kmin)
    while k <= kmax:
        x = X(k)
        c.line(x, H - B, x, H - B + 5, (0, 0, 0))
        c.text(int(x) - 4 * len(str(k)), H - B + 10, str(k))
        k += step
    c.text(W // 2 - 4, H - 18, "k")
    c.line(L, T, L, H - B, (0, 0, 0))
    c.line(L, H - B, W - R, H - B, (0, 0, 0))
    for t in tolerances:
        c.line(L, Y(100 * t), W - R, Y(100 * t), (120, 120, 120), dash=6)
        c.text(W - R - 80, int(Y(100 * t)) - 14, "T=%g%%" % (100 * t), (90, 90, 90))
    for m in marks:
        c.line(X(m), T, X(m), H - B, (200, 40, 40), dash=3)
    for col, colour in ((1, (31, 119, 180)), (2, (255, 127, 14))):
        pts = [(X(r[0]), Y(100 * r[col])) for r in rows if r[col] > 0]
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            c.line(x0, y0, x1, y1, colour, width=2)
    c.text(L + 10, 8, "HAUSDORFF", (31, 119, 180))
    c.text(L + 110, 8, "RMS", (255, 127, 14))
    c.text(L + 160, 8, title.upper(), (0, 0, 0))
    open(out, "wb").write(c.png())


if __name__ == "__main__":
    main()
