#!/usr/bin/env python3
"""Facts about a PNG screenshot, as one JSON line, for tests/it/html_browser.rs.

    png_check.py SHOT.png [--colour NAME=#rrggbb@x0,y0,x1,y1]...

Prints {"width", "height", "distinct_colours", "non_white_fraction",
"counts": {NAME: n}}: `counts` is the number of pixels within 8 per channel
of the colour inside the box (x1, y1 exclusive; clipped to the image).
Decoding is Pillow's; the judging (thresholds) is the test's.
"""

import argparse
import json
import sys

from PIL import Image


def parse_colour(spec):
    name, rest = spec.split("=", 1)
    colour, box = rest.split("@", 1)
    colour = colour.lstrip("#")
    rgb = tuple(int(colour[i : i + 2], 16) for i in (0, 2, 4))
    x0, y0, x1, y1 = (int(v) for v in box.split(","))
    return name, rgb, (x0, y0, x1, y1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("png")
    ap.add_argument("--colour", action="append", default=[], type=parse_colour)
    args = ap.parse_args()
    img = Image.open(args.png).convert("RGB")
    w, h = img.size
    colours = img.getcolors(maxcolors=w * h) or []
    white = sum(n for n, c in colours if min(c) >= 250)
    counts = {}
    for name, rgb, (x0, y0, x1, y1) in args.colour:
        box = (max(0, x0), max(0, y0), min(w, x1), min(h, y1))
        n = 0
        if box[0] < box[2] and box[1] < box[3]:
            crop = img.crop(box)
            cw, ch = crop.size
            for k, c in crop.getcolors(maxcolors=cw * ch) or []:
                if all(abs(c[i] - rgb[i]) <= 8 for i in range(3)):
                    n += k
        counts[name] = n
    json.dump(
        {
            "width": w,
            "height": h,
            "distinct_colours": len(colours),
            "non_white_fraction": 1.0 - white / float(w * h),
            "counts": counts,
        },
        sys.stdout,
    )
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
