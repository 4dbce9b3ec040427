#!/usr/bin/env python3
"""The web page's own words before the program runs (issue 24).

    page-words.py --output page_words.js po/es.po po/de.po ...

The page's words (app/web/page.js's lightlabTr("...")) come from the
program's catalogs, through its i18n::tr, once the program runs. Before
that, while the WebAssembly downloads, the page says "Loading LightLab…":
this script writes those words' translations, read from the same catalogs,
as a table the page's script holds from its first line (a --pre-js before
page.js, app/web/web.cmake):

    var lightlabEarlyWords = {"es": {"Loading LightLab…": "Cargando LightLab…", ...}, ...};

Only the messages whose references name app/web/page.js, translated and not
fuzzy; a language's code is its catalog's file name (es.po: es).
"""

import argparse
import json
import os

from po_catalog import entries

PAGE = "app/web/page.js"


def page_words(path):
    words = {}
    for e in entries(path):
        if e["msgid"] and e["msgstrs"] and e["msgstrs"][0] and e["msgctxt"] is None and "fuzzy" not in e["flags"] \
           and any(r.split(":")[0] == PAGE for r in e["refs"]):
            words[e["msgid"]] = e["msgstrs"][0]
    return words


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--output", required=True)
    parser.add_argument("catalogs", nargs="+")
    args = parser.parse_args()
    table = {os.path.splitext(os.path.basename(p))[0]: page_words(p) for p in sorted(args.catalogs)}
    text = ("// Made by scripts/page-words.py from the catalogs: the page's own words\n"
            "// (app/web/page.js) before the program runs.\n"
            "var lightlabEarlyWords = %s;\n" % json.dumps(table, ensure_ascii=False, sort_keys=True))
    with open(args.output + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(args.output + ".tmp", args.output)


if __name__ == "__main__":
    main()
