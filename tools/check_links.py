#!/usr/bin/env python3
"""Checks the relative links of the README and the book (docs/src): every
`[text](path)` and `[text](path#anchor)` that is not a URL must name a file
that exists, and an anchor must be a heading of that file (GitHub's and
mdBook's anchor rule: lower case, punctuation dropped, spaces to hyphens).
Every page of docs/src must also be listed in SUMMARY.md. Prints each broken
link and exits 1 if there is any.

    python3 tools/check_links.py
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^(```|~~~)")


def anchors(path):
    out = set()
    fenced = False
    for line in open(path, encoding="utf-8"):
        if FENCE.match(line):
            fenced = not fenced
        m = re.match(r"#{1,6} (.*)", line)
        if m and not fenced:
            a = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            out.add(a)
    return out


def links(path):
    fenced = False
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if fenced:
            continue
        for m in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            yield n, m.group(1)


def main():
    pages = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "ARCHITECTURE.md"),
             os.path.join(ROOT, "CHANGELOG.md")]
    src = os.path.join(ROOT, "docs", "src")
    for d, _, files in os.walk(src):
        pages += [os.path.join(d, f) for f in sorted(files) if f.endswith(".md")]
    bad = []
    for page in pages:
        for n, target in links(page):
            if re.match(r"[a-z]+:", target):
                continue  # https:, mailto:
            file, _, anchor = target.partition("#")
            dest = page if not file else os.path.normpath(os.path.join(os.path.dirname(page), file))
            where = f"{os.path.relpath(page, ROOT)}:{n}"
            if not os.path.exists(dest):
                bad.append(f"{where}: {target}: no such file")
            elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                bad.append(f"{where}: {target}: no heading #{anchor} in {os.path.relpath(dest, ROOT)}")
    summary = open(os.path.join(src, "SUMMARY.md"), encoding="utf-8").read()
    for page in pages:
        if page.startswith(src) and not page.endswith("SUMMARY.md"):
            rel = os.path.relpath(page, src)
            if f"({rel})" not in summary:
                bad.append(f"docs/src/SUMMARY.md: does not list {rel}")
    for b in bad:
        print(b)
    if bad:
        print(f"{len(bad)} broken links", file=sys.stderr)
        return 1
    print(f"links: {len(pages)} pages checked, none broken")
    return 0


if __name__ == "__main__":
    sys.exit(main())
