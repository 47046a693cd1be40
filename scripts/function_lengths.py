#!/usr/bin/env python3
"""Prints the N longest function bodies in C++ sources (default: src/, N = 10).

Usage: scripts/function_lengths.py [-n N] [--min LINES] [paths...]

A function is a brace block at namespace or class level whose opening line looks like a
definition (a parenthesised parameter list before the brace, not a control statement, class,
struct, enum, namespace or initialiser). Its length counts the lines from the signature to the
closing brace, so it is what a reader scrolls through. Lambdas count towards their enclosing
function. Comments and string literals are blanked before braces are counted.
"""
import argparse
import os
import re
import sys

NOT_FUNCTION = re.compile(r"^\s*(namespace|class|struct|enum|union|extern\s+\"C\"\s*$)|=\s*$|=\s*\{")
CONTROL = re.compile(r"^\s*(if|for|while|switch|do|else|try|catch)\b")


def strip(text):
    """Blanks comments, string and char literals, keeping newlines."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            m = re.match(r'R"([^(]*)\(', text[i - 1:i + 20]) if c == '"' and i and text[i - 1] == "R" else None
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                j = n if end < 0 else end + len(m.group(1)) + 2
            else:
                j = i + 1
                while j < n and text[j] != c:
                    j += 2 if text[j] == "\\" else 1
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """Yields (lines, name, first_line) for each top-level function body in `path`."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip(f.read())
    depth_kinds = []  # per open brace: "scope" (namespace/class) or "body"/"other"
    header_start = 0  # offset where the current declaration starts
    line_of = lambda off: text.count("\n", 0, off) + 1
    i = 0
    while i < len(text):
        c = text[i]
        if c in ";}" and (not depth_kinds or depth_kinds[-1] == "scope"):
            if c == "}" and depth_kinds:
                depth_kinds.pop()
            header_start = i + 1
        elif c == "{":
            inside_body = any(k != "scope" for k in depth_kinds)
            if inside_body:
                depth_kinds.append("other")
            else:
                header = text[header_start:i]
                flat = " ".join(header.split())
                if NOT_FUNCTION.search(flat) or not flat or ")" not in flat or CONTROL.match(flat):
                    kind = "scope" if re.match(r"^\s*(namespace|class|struct|union|extern)", flat) or not flat.endswith(")") and "(" not in flat else "other"
                    if kind == "other":
                        # An initialiser or enum body: skip it as a unit.
                        depth = 1
                        j = i + 1
                        while j < len(text) and depth:
                            depth += {"{": 1, "}": -1}.get(text[j], 0)
                            j += 1
                        i = j
                        header_start = i
                        continue
                    depth_kinds.append("scope")
                    header_start = i + 1
                else:
                    depth = 1
                    j = i + 1
                    while j < len(text) and depth:
                        depth += {"{": 1, "}": -1}.get(text[j], 0)
                        j += 1
                    start = header_start + (len(header) - len(header.lstrip()))
                    name = re.sub(r"\s*\(.*", "", flat.split("(")[0] + "(")
                    name = name.split()[-1] if name.split() else "?"
                    first, last = line_of(start), line_of(j - 1)
                    yield last - first + 1, name, first
                    i = j
                    header_start = i
                    continue
        i += 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=10, help="how many to print (0: all)")
    ap.add_argument("--min", type=int, default=0, help="only functions of at least this many lines")
    ap.add_argument("paths", nargs="*", default=["src"])
    args = ap.parse_args()
    rows = []
    for top in args.paths:
        files = [top] if os.path.isfile(top) else [
            os.path.join(d, f) for d, _, fs in os.walk(top) for f in fs
            if f.endswith((".cpp", ".hpp", ".cc", ".h"))]
        for path in sorted(files):
            for length, name, line in functions(path):
                if length >= args.min:
                    rows.append((length, f"{path}:{line}", name))
    rows.sort(key=lambda r: (-r[0], r[1]))
    for length, where, name in rows[: args.n or None]:
        print(f"{length:5d}  {where:45s} {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
