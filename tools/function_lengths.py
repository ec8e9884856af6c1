#!/usr/bin/env python3
"""Lengths of the C++ functions in a tree, from signature to closing brace.

  tools/function_lengths.py [--max N] [--top K] PATH...

Prints the K longest functions; with --max, exits 1 when one is longer than N lines.
A function is a brace block whose head ends in a parameter list (and qualifiers) and that
is not inside another function; lambdas count towards the function that holds them.
"""
import argparse
import pathlib
import re
import sys

CONTAINER = re.compile(r"^\s*(template\s*<.*>\s*)?(namespace|class|struct|union|enum)\b|extern\s+\"C\"")
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try)\b")
FUNCTION = re.compile(r"\)\s*(const|noexcept|override|final|mutable|->\s*[\w:<>,\s*&]+|\s)*$", re.S)


def strip(text):
    """Blank out comments, strings and character literals, keeping line breaks."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    text = strip(path.read_text())
    stack, found = [], []  # stack of (kind, head, first line)
    head_start, line = 0, 1
    head_line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        if c in ";{}":
            head = text[head_start:i]
            in_function = any(kind == "function" for kind, _, _ in stack)
            if c == "{":
                words = " ".join(head.split())
                if in_function:
                    kind = "block"
                elif CONTAINER.search(words):
                    kind = "container"
                elif "(" in words and FUNCTION.search(words) and not CONTROL.match(words):
                    kind = "function"
                else:
                    kind = "block"
                stack.append((kind, words, head_line))
            elif c == "}" and stack:
                kind, words, first = stack.pop()
                if kind == "function":
                    name = re.sub(r"\s*\(.*", "", words).split(" ")[-1]
                    found.append((line - first + 1, f"{path}:{first}", name))
            head_start = i + 1
            head_line = line
        elif not text[head_start:i].strip():
            head_line = line
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("paths", nargs="+", type=pathlib.Path)
    ap.add_argument("--max", type=int)
    ap.add_argument("--top", type=int, default=10)
    args = ap.parse_args()
    files = []
    for p in args.paths:
        files += sorted(p.rglob("*")) if p.is_dir() else [p]
    found = [f for p in files if p.suffix in (".h", ".cpp") for f in functions(p)]
    found.sort(reverse=True)
    for length, where, name in found[: args.top]:
        print(f"{length:5d}  {name:40s} {where}")
    if args.max is not None:
        over = [f for f in found if f[0] > args.max]
        if over:
            print(f"{len(over)} function(s) longer than {args.max} lines", file=sys.stderr)
            return 1
        print(f"all {len(found)} functions at most {args.max} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
