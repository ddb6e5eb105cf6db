"""Makes src/content/fonts/quatlab-math.woff2, the math font of the chapter pages: a subset of Latin
Modern Math (the OpenType math font of Computer Modern, the face of the report and of KaTeX) with the
characters the formulas use, their size variants and stretchy parts (the MATH table), and no layout
features. The pages render their MathML natively with it (src/content/mathml.ts, prose.css), so every
browser shows the same TeX face instead of whatever math font the system has.

Latin Modern Math is under the GUST Font License; a modified (here: subset) copy must not carry the
original name, so the subset is renamed "Quatlab Math". Its notice is in src/content/fonts/README.md.

  apt-get download fonts-lmodern && dpkg-deb -x fonts-lmodern_*.deb /tmp/lm   (Debian's package)
  pip install fonttools brotli
  npm run build && python3 scripts/make-math-font.py /tmp/lm/usr/share/texmf/fonts/opentype/public/lm-math/latinmodern-math.otf

It also writes src/content/fonts/quatlab-math.json, the code points the font covers, which
tests/unit/content-mathml.test.ts checks every chapter's formulas against: after new content uses a
new symbol, run this again.
"""

import glob
import html
import json
import os
import re
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "src/content/fonts/quatlab-math.woff2")
COVERAGE = os.path.join(ROOT, "src/content/fonts/quatlab-math.json")
FAMILY = "Quatlab Math"


def ranges(*pairs):
    out = set()
    for a, b in pairs:
        out.update(range(a, b + 1))
    return out


# Always in: printable ASCII, the Greek letters, and math italic Latin and Greek, which browsers
# substitute for every single-letter identifier. The bold and double-struck letters that
# src/content/mathml.ts substitutes for KaTeX's mathvariant come in as the pages use them.
BASE = (ranges((0x20, 0x7E), (0x391, 0x3A9), (0x3B1, 0x3C9), (0x1D434, 0x1D467), (0x1D6E2, 0x1D71B)) | {0xAF, 0x3D1, 0x3D5, 0x3F0, 0x3F1, 0x3F5, 0x210E}) - {0x1D455}  # (U+1D455 is the hole of italic h, U+210E)


def used_in_pages():
    """Every character inside <math> on the built chapter pages (dist/chapters)."""
    found = set()
    pages = glob.glob(os.path.join(ROOT, "dist/chapters/*.html"))
    if not pages:
        sys.exit("no dist/chapters/*.html: run `npm run build` first")
    for page in pages:
        text = open(page, encoding="utf-8").read()
        for m in re.findall(r"<math.*?</math>", text, re.S):
            found.update(ord(c) for c in html.unescape(re.sub(r"<[^>]+>", "", m)))
    return found


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    source = sys.argv[1]
    font = TTFont(source)
    cmap = font.getBestCmap()
    wanted = BASE | used_in_pages()
    missing = sorted(c for c in wanted if c not in cmap and c > 0x20 and c != 0x3A2)
    if missing:
        print("not in Latin Modern Math (browsers fall back to the system math font):", " ".join(f"U+{c:04X}" for c in missing))
    unicodes = sorted(c for c in wanted if c in cmap)

    options = subset.Options()
    options.layout_features = []  # no ssty/dtls substitutions: they would pull in hundreds of glyphs
    options.flavor = "woff2"
    options.hinting = False
    options.name_IDs = ["*"]
    sub = subset.Subsetter(options)
    sub.populate(unicodes=unicodes)
    sub.subset(font)

    # Renamed, as the GUST Font License asks of a modified copy.
    for rec in font["name"].names:
        if rec.nameID in (1, 3, 4, 16):
            rec.string = FAMILY
        elif rec.nameID == 6:
            rec.string = FAMILY.replace(" ", "")
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    font.save(OUT)
    with open(COVERAGE, "w", encoding="utf-8") as f:
        json.dump({"family": FAMILY, "source": "Latin Modern Math 1.959 (Debian fonts-lmodern 2.005)", "unicodes": unicodes}, f)
        f.write("\n")
    print(f"{OUT}: {os.path.getsize(OUT)} bytes, {len(unicodes)} code points, {len(font.getGlyphOrder())} glyphs")


if __name__ == "__main__":
    main()
