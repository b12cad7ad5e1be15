#!/usr/bin/env python3
"""The length of each function defined in C++ files, longest first: tools/function-lengths.py
[--over N] FILE...  With --over N, lists only those longer than N lines and exits 1 if any is.

A function is a definition that opens a brace at namespace level (outside any class or function
body) after a parameter list; its length is its lines from the signature's first to the closing
brace. Braces in strings, characters and comments are skipped."""
import re
import signal
import sys


def strip(text):
    """The text with comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    text = strip(open(path, encoding="utf-8").read())
    # preprocessor lines (with their continuations) are not C++ for this purpose
    lines, continued = [], False
    for line in text.split("\n"):
        directive = continued or line.lstrip().startswith("#")
        continued = directive and line.rstrip().endswith("\\")
        lines.append("" if directive else line)
    found = []
    # depth of braces that are namespaces (transparent) vs. anything else
    stack = []  # kinds: "ns" or "other" or "fn"
    start_line = None
    name = None
    pending = ""  # the text since the last ; or } at namespace level, for the signature
    pending_line = 0
    for ln, line in enumerate(lines, 1):
        for c in line:
            inside = any(k != "ns" for k in stack)
            if c == "{":
                if not inside:
                    sig = pending.strip()
                    if re.match(r"^(inline\s+)?namespace\b", sig) or sig.startswith('extern "C"') or sig == "":
                        stack.append("ns")
                    elif "(" in sig and not re.search(r"\b(class|struct|union|enum)\b[^(]*$", sig.split("(")[0]) \
                            and not re.search(r"=\s*$", sig):
                        stack.append("fn")
                        start_line = pending_line
                        m = re.search(r"([~\w:]+)\s*\(", sig)
                        name = m.group(1) if m else sig[:40]
                    else:
                        stack.append("other")
                else:
                    stack.append("other")
                pending = ""
            elif c == "}":
                kind = stack.pop() if stack else "ns"
                if kind == "fn":
                    found.append((ln - start_line + 1, path, start_line, name))
                pending = ""
            elif c == ";" and not inside:
                pending = ""
            else:
                if not inside:
                    if not pending.strip() and not c.isspace():
                        pending_line = ln
                    pending += c
        if not any(k != "ns" for k in stack):
            pending += "\n"
    return found


def main(argv):
    over = None
    if len(argv) > 2 and argv[1] == "--over":
        over = int(argv[2])
        argv = argv[2:]
    rows = sorted((f for path in argv[1:] for f in functions(path)), reverse=True)
    if over is not None:
        rows = [r for r in rows if r[0] > over]
    for length, path, line, name in rows:
        print(f"{length:5d}  {path}:{line}  {name}")
    return 1 if over is not None and rows else 0


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # a reader that stops early (head) ends it quietly
    sys.exit(main(sys.argv))
