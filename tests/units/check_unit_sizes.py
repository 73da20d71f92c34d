#!/usr/bin/env python3
"""Checks the size of every unit under the given folders (docs/architecture.md,
"Units"): no function longer than 120 lines, no source file longer than 600
lines unless its opening comment says why ("Over 600 lines" in its first 30
lines). Prints every unit over its limit and exits with 1 when there is one.

Functions are found by matching braces after comments, string and character
literals and preprocessor lines are blanked: a block opened after a ')'
outside any function (and not a namespace, class, struct, enum or union) is a
function body, lambdas and local classes inside it count towards it.
"""
import pathlib
import re
import sys

FUNCTION_LIMIT = 120
FILE_LIMIT = 600
REASON = "Over 600 lines"


def blank(match):
    return re.sub(r"[^\n]", " ", match.group(0))


def strip(text):
    out = []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ")" + (m.group(1) if m else "") + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            quote, j = text[i], i + 1
            while j < n and text[j] != quote and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j += 1
        else:
            out.append(text[i])
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", text[i:j]))
        i = j
    return re.sub(r"(?m)^[ \t]*#.*$", blank, "".join(out))


def long_functions(path):
    code = strip(path.read_text(encoding="utf-8"))
    stack, found = [], []
    line, head_start, start, name = 1, 0, 0, "?"
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == ";":
            head_start = i + 1
        elif c == "{":
            head = code[head_start:i]
            if "fn" in stack:
                kind = "inner"
            elif ")" in head and not re.search(r"\b(namespace|class|struct|enum|union)\b", head):
                kind, start = "fn", line
                names = re.findall(r"([~\w:]+)\s*\(", head)
                name = names[0] if names else "?"
            else:
                kind = "other"
            stack.append(kind)
            head_start = i + 1
        elif c == "}":
            if stack and stack.pop() == "fn" and line - start + 1 > FUNCTION_LIMIT:
                found.append((line - start + 1, start, name))
            head_start = i + 1
    return found


def main(folders):
    problems = []
    for folder in folders:
        for path in sorted(pathlib.Path(folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp"):
                continue
            lines = path.read_text(encoding="utf-8").count("\n")
            head = "\n".join(path.read_text(encoding="utf-8").split("\n")[:30])
            if lines > FILE_LIMIT and REASON not in head:
                problems.append(f"{path}: {lines} lines, over {FILE_LIMIT} with no reason at its top")
            for length, start, name in long_functions(path):
                problems.append(f"{path}:{start}: {name} is {length} lines, over {FUNCTION_LIMIT}")
    for p in problems:
        print(p)
    print(f"{len(problems)} unit(s) over their limits")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
