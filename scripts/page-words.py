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

ESCAPES = {"n": "\n", "t": "\t", '"': '"', "\\": "\\", "r": "\r"}
PAGE = "app/web/page.js"


def unquote(text):
    text = text.strip()
    if len(text) < 2 or text[0] != '"' or text[-1] != '"':
        return ""
    out = []
    i, body = 0, text[1:-1]
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body):
            out.append(ESCAPES.get(body[i + 1], body[i + 1]))
            i += 2
        else:
            out.append(body[i])
            i += 1
    return "".join(out)


def entries(path):
    """Each entry of a .po file: its references, flags, msgctxt, msgid, msgstr."""
    found = []
    entry = None
    field = None

    def fresh():
        return {"refs": [], "flags": [], "msgctxt": None, "msgid": "", "msgstr": ""}

    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line.strip():
                entry, field = None, None
                continue
            if entry is None:
                entry = fresh()
                found.append(entry)
            if line.startswith("#:"):
                entry["refs"] += line[2:].split()
            elif line.startswith("#,"):
                entry["flags"] += [f.strip() for f in line[2:].split(",")]
            elif line.startswith("#"):
                continue
            elif line.startswith('"') and field:
                entry[field] += unquote(line)
            else:
                keyword, _, rest = line.partition(" ")
                field = {"msgctxt": "msgctxt", "msgid": "msgid", "msgstr": "msgstr",
                         "msgstr[0]": "msgstr"}.get(keyword)
                if field:
                    entry[field] = unquote(rest)
    return found


def page_words(path):
    words = {}
    for e in entries(path):
        if e["msgid"] and e["msgstr"] and e["msgctxt"] is None and "fuzzy" not in e["flags"] and \
           any(r.split(":")[0] == PAGE for r in e["refs"]):
            words[e["msgid"]] = e["msgstr"]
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
