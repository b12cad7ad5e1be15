#!/usr/bin/env python3
"""Every file or directory that the README and docs/*.md cite exists in the repository.

A citation is a relative path that starts with one of the repository's top-level directories
(tests/, tools/, include/, src/, adapters/, apps/, python/, examples/, configs/, bench/, docs/,
.ci/) and names a file with an extension or a directory ending in "/". Paths under out/ and
build/ (made by commands) are not citations. Exit 1 naming each missing one.
"""
import os
import re
import sys

ROOTS = ("tests", "tools", "include", "src", "adapters", "apps", "python", "examples", "configs", "bench", "docs", ".ci")
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w./*{},-]*[\w/*}])" % "|".join(re.escape(r) for r in ROOTS))


def expand(path):
    """configs/paper-2d-*.yaml and {a,b} alternatives: every spelling the text stands for"""
    m = re.search(r"\{([^}]*)\}", path)
    if m:
        out = []
        for alt in m.group(1).split(","):
            out += expand(path[:m.start()] + alt + path[m.end():])
        return out
    return [path]


def exists(src, path):
    import glob
    if "*" in path:
        return bool(glob.glob(os.path.join(src, path)))
    return os.path.exists(os.path.join(src, path))


def citations(text):
    for m in PATH.finditer(text):
        p = m.group(1).rstrip(".,")
        last = p.rstrip("/").split("/")[-1]
        if p.endswith("/") or "." in last or "*" in last:
            yield p


def main(src):
    docs = [os.path.join(src, "README.md")] + sorted(
        os.path.join(src, "docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md"))
    missing = []
    count = 0
    for doc in docs:
        with open(doc, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                for cited in citations(line):
                    for p in expand(cited):
                        count += 1
                        if not exists(src, p):
                            missing.append(f"{os.path.relpath(doc, src)}:{n}: {p}")
    for m in missing:
        print(f"impctl: error: cited but missing: {m}", file=sys.stderr)
    print(f"{count} citations checked in {len(docs)} documents, {len(missing)} missing")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")))
