"""Output files that never fail silently: the folders are created, and the file is closed inside
the call, so a failed write or flush raises (exit code 1). A file left to the garbage collector,
as in open(p, "w").write(t) or json.dump(x, open(p, "w")), loses a failed flush (a full disk)
with no error and exit code 0."""

import json
import os


def make_parent(path):
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)


def write_text(path, text):
    make_parent(path)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def write_json(path, obj, indent=1, newline=False):
    write_text(path, json.dumps(obj, indent=indent) + ("\n" if newline else ""))
