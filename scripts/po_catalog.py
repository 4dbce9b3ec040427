"""A .po catalog's entries, for the build's scripts (page-words.py,
subset-cjk-font.py). The program reads the catalogs with core's own parser
(i18n::parsePo); this is the same reading for Python, in one place.

    from po_catalog import entries
    for e in entries("po/es.po"):
        e["msgid"], e["msgstrs"], e["msgctxt"], e["refs"], e["flags"]
"""

ESCAPES = {"n": "\n", "t": "\t", '"': '"', "\\": "\\", "r": "\r"}


def unquote(text):
    """The string of a .po line's "quoted" part, its C escapes undone."""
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
    """Each entry of a .po file (the header, msgid "", among them), obsolete
    ones (#~) left out: its references ("app/web/page.js"), flags ("fuzzy",
    "c-format"), msgctxt (None without one), msgid, and msgstrs (msgstr, or
    msgstr[0], msgstr[1], ... of a plural), continuation lines joined."""
    found = []
    entry = None
    field = None  # what a continuation line adds to: ("msgid",) or ("msgstrs", N)
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line.strip():
                entry, field = None, None
                continue
            if line.startswith("#~"):
                continue
            if entry is None:
                entry = {"refs": [], "flags": [], "msgctxt": None, "msgid": "", "msgstrs": []}
                found.append(entry)
            if line.startswith("#:"):
                entry["refs"] += line[2:].split()
            elif line.startswith("#,"):
                entry["flags"] += [f.strip() for f in line[2:].split(",")]
            elif line.startswith("#"):
                continue
            elif line.startswith('"') and field:
                if field[0] == "msgstrs":
                    entry["msgstrs"][field[1]] += unquote(line)
                else:
                    entry[field[0]] = (entry[field[0]] or "") + unquote(line)
            else:
                keyword, _, rest = line.partition(" ")
                if keyword.startswith("msgstr"):
                    entry["msgstrs"].append(unquote(rest))
                    field = ("msgstrs", len(entry["msgstrs"]) - 1)
                elif keyword in ("msgctxt", "msgid", "msgid_plural"):
                    if keyword != "msgid_plural":
                        entry[keyword] = unquote(rest)
                    field = (keyword,) if keyword != "msgid_plural" else None
                else:
                    field = None
    return found
