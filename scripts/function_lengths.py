#!/usr/bin/env python3
"""Lines of every function body in C++ sources (a heuristic: a '{' that
follows a ')' (optionally const/noexcept/override/-> T) opens a function
unless the text before names a control statement or a lambda). Prints the
longest first.
  usage: function_lengths.py [--top N] FILE...
"""
import re, sys

def strip(text):
    # remove comments and string/char literals, keep newlines
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i); j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2); j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j)); i = j
        elif c == '"' or c == "'":
            if c == '"' and i > 0 and text[i-1] == 'R':
                m = re.match(r'"([^(]*)\(', text[i:])
                end = text.find(")" + m.group(1) + '"', i)
                out.append('""' + "\n" * text.count("\n", i, end)); i = end + len(m.group(1)) + 2
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c); i = j + 1
        else:
            out.append(c); i += 1
    return "".join(out)

CONTROL = re.compile(r"\b(if|for|while|switch|catch|return)\s*\(")
def functions(path):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    res = []
    stack = []  # (is_function, name, start_line)
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            before = text[max(0, i - 300):i]
            head = re.sub(r"\s+", " ", before).rstrip()
            head = re.sub(r"(const|noexcept|override|final|mutable|&&|&)\s*$", "", head).rstrip()
            head = re.sub(r"->\s*[\w:<>,\s*&]+$", "", head).rstrip()
            is_fn = False; name = ""
            if head.endswith(")") :
                # find the matching '('
                depth = 0
                for k in range(len(head) - 1, -1, -1):
                    if head[k] == ")": depth += 1
                    elif head[k] == "(":
                        depth -= 1
                        if depth == 0: break
                pre = head[:k].rstrip()
                m = re.search(r"([~\w:]+|operator\S+)$", pre)
                if m and not CONTROL.search(head[max(0,k-10):k+1]) and not pre.endswith("]") and m.group(1) not in ("if","for","while","switch","catch","return","sizeof"):
                    is_fn = not any(f for f, _, _ in stack)  # outermost function only
                    name = m.group(1)
            else:
                # constructor initializer lists: ") : a_(x), b_(y) {"
                m = re.search(r"([~\w:]+)\([^()]*\)\s*:\s*[\w_]+[({]", head)
                if m and not any(f for f, _, _ in stack):
                    is_fn, name = True, m.group(1)
            stack.append((is_fn, name, line))
        elif c == "}":
            if stack:
                is_fn, name, start = stack.pop()
                if is_fn:
                    res.append((line - start + 1, name, path, start))
    return res

args = sys.argv[1:]
top = 20
if args and args[0] == "--top":
    top = int(args[1]); args = args[2:]
allf = []
for p in args:
    allf += functions(p)
allf.sort(reverse=True)
print(f"{len(allf)} functions, {sum(1 for f in allf if f[0] > 60)} over 60 lines")
for n, name, path, start in allf[:top]:
    print(f"{n:5d}  {name}  {path}:{start}")
