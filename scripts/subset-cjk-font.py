#!/usr/bin/env python3
"""The web page's Chinese glyphs (issue 24): Noto Sans CJK SC cut down to the
characters the catalogs' translations use.

    subset-cjk-font.py --font NotoSansCJK-Regular.ttc --face 2 \
        --output subset.otf [--pyftsubset pyftsubset] po/zh_CN.po [MORE.po ...]

Every character beyond ASCII in the catalogs' msgstr text (their headers' too:
View > Language names each language in its own name) goes into the subset,
so a new Chinese message's characters are in the next build without a list
to keep. The desktop merges the same characters from the whole font that
fontconfig finds (app/ui/font_lookup.cpp); the page has no fontconfig and
the whole face is 16 MB, so the build (app/web/web.cmake) embeds this subset.

pyftsubset is Debian's fonttools. Kept out: hinting (stb_truetype, which
Dear ImGui draws with, ignores it), OpenType layout (Dear ImGui shapes
nothing), the vertical metrics; what is left is outlines, cmap, horizontal
metrics and the names (the licence asks that the copyright notice stays).
"""

import argparse
import os
import subprocess
import sys
import tempfile

from po_catalog import entries

def characters(paths):
    seen = set()
    for path in paths:
        for e in entries(path):
            for text in e["msgstrs"]:
                seen.update(c for c in text if ord(c) > 0x7F)
    return "".join(sorted(seen))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--font", required=True, help="the font collection (.ttc) or font")
    parser.add_argument("--face", type=int, default=0, help="the face's index in a collection")
    parser.add_argument("--output", required=True)
    parser.add_argument("--pyftsubset", default="pyftsubset")
    parser.add_argument("catalogs", nargs="+")
    args = parser.parse_args()

    text = characters(args.catalogs)
    if not text:
        sys.exit("subset-cjk-font: the catalogs use no character beyond ASCII")
    with tempfile.NamedTemporaryFile("w", encoding="utf-8", suffix=".txt", delete=False) as chars:
        chars.write(text)
    try:
        subprocess.run([args.pyftsubset, args.font, "--font-number=%d" % args.face,
                        "--text-file=" + chars.name, "--output-file=" + args.output,
                        "--no-hinting", "--layout-features=", "--drop-tables+=vhea,vmtx,VORG,DSIG",
                        "--notdef-outline"], check=True)
    finally:
        os.unlink(chars.name)
    print("subset-cjk-font: %d characters, %s: %d bytes" % (len(text), args.output, os.path.getsize(args.output)))


if __name__ == "__main__":
    main()
