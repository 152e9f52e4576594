#!/usr/bin/env python3
"""Write DIR/pkg/build.js: the offline copy's version and the SHA-256 of every file it keeps.

Usage: build_manifest.py DIR   (DIR is web/, or a copy of it)

web/sw.js reads it: it stores exactly these files, checks each one against its hash when it
stores it and when it serves it, and fetches a damaged or missing one again (issue 20, item 9).
The version is a hash of all of them, so any change to a file of the page is a new build.
Called by scripts/lib/tools.sh after every wasm build, and by the browser tests' harness (a
test run after an edit of web/js then serves a manifest that matches the files).
"""
import hashlib
import json
import os
import sys

SKIPPED = ('sw.js', 'pkg/build.js')  # the worker itself and this file: never in the copy


def files(root):
    listed = []
    for top, dirs, names in os.walk(root):
        dirs.sort()
        for name in sorted(names):
            path = os.path.relpath(os.path.join(top, name), root).replace(os.sep, '/')
            if path in SKIPPED or name.startswith('.') or path.endswith('.d.ts'):
                continue
            listed.append(path)
    return listed


def main(root):
    hashes = {}
    version = hashlib.sha256()
    for path in files(root):
        data = open(os.path.join(root, path), 'rb').read()
        hashes[path] = hashlib.sha256(data).hexdigest()
        version.update(path.encode() + b'\0' + data)
    # The page itself is also asked for as "./" (the folder's index).
    table = {'./': hashes['index.html'], **hashes}
    text = (
        "// Written by scripts/lib/build_manifest.py: the offline copy's version, and each file's SHA-256.\n"
        f"self.QSD_BUILD = {json.dumps(version.hexdigest()[:16])};\n"
        f"self.QSD_FILES = {json.dumps(table, indent=0)};\n"
    )
    target = os.path.join(root, 'pkg', 'build.js')
    old = open(target).read() if os.path.exists(target) else None
    if old != text:  # unchanged files keep their build.js (and its time stamp)
        with open(target, 'w') as out:
            out.write(text)


if __name__ == '__main__':
    if len(sys.argv) != 2 or not os.path.isfile(os.path.join(sys.argv[1], 'index.html')):
        sys.exit('build_manifest.py: DIR: give the web/ folder (it holds index.html)')
    main(sys.argv[1])
