#!/usr/bin/env python3
"""The built-in lessons', challenges' and exercises' texts as a .po fragment.

The built-ins are written in their own JSON formats inside C++ raw strings
(core/src/builtin_*.cpp), where xgettext sees no message. This reads each
raw string as JSON and writes every text a student reads (titles, notes,
tasks, case names, hints, parameter labels; not those of scenes written
inline) as an entry referring to its file, with its key path as the
translators' comment. scripts/update-translations.sh joins it to
xgettext's template; the program looks them up by their English
(lightlab/text_translations.hpp).

  python3 scripts/extract-builtin-texts.py OUTPUT.po
"""
import json
import re
import sys

FILES = ["core/src/builtin_lessons.cpp", "core/src/builtin_challenges.cpp", "core/src/builtin_exercises.cpp"]
TEXT_KEYS = {"title", "notes", "task", "name", "hint", "label"}
RAW = re.compile(r'R"json\((.*?)\)json"', re.S)
# A raw string cut for a value computed in C++ (the Blinn-Phong exponent's answer).
SPLICE = re.compile(r'\)json"\s*\+\s*[A-Za-z_][A-Za-z_0-9]*\s*\+\s*R"json\(')


def texts(node, path, out):
    if isinstance(node, dict):
        for key, value in node.items():
            where = f"{path}.{key}" if path else key
            if key == "scene":
                continue  # a scene written inline: its keys are not texts
            if key in TEXT_KEYS and isinstance(value, str):
                out.append((where, value))
            else:
                texts(value, where, out)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            texts(value, f"{path}[{i}]", out)


def quoted(text):
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\t", "\\t")
    lines = escaped.split("\n")
    if len(lines) == 1:
        return f'"{escaped}"'
    parts = [line + "\\n" for line in lines[:-1]] + ([lines[-1]] if lines[-1] else [])
    return '""\n' + "\n".join(f'"{p}"' for p in parts)


def main():
    entries = {}  # English -> (files, comments), in the order first met
    for file in FILES:
        with open(file, encoding="utf-8") as f:
            source = SPLICE.sub("0", f.read())
        for raw in RAW.findall(source):
            document = json.loads(raw)
            name = document.get("id") or document.get("title") or file
            found = []
            texts(document, "", found)
            for path, text in found:
                if not text:
                    continue
                files, comments = entries.setdefault(text, ([], []))
                if file not in files:
                    files.append(file)
                comments.append(f"{name}: {path}")
    out = ['msgid ""', 'msgstr ""', '"Content-Type: text/plain; charset=UTF-8\\n"', ""]
    for text, (files, comments) in entries.items():
        out += [f"#. {c}" for c in comments]
        out += [f"#: {f}" for f in files]
        out += [f"msgid {quoted(text)}", 'msgstr ""', ""]
    with open(sys.argv[1], "w", encoding="utf-8") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()
