#!/usr/bin/env python3
"""The house's rules, read from the source: each room includes and links only rooms below it,
every exception the project throws is a hamilton::Error, the drawing code never goes back to
the families or the algebra, and no function is longer than 80 lines. The build holds the include
arrows too (CMakeLists.txt, hamilton_room); this says which arrows are allowed, so a link
added up the house fails here. Exit 0 when all hold; otherwise one line per breach, exit 1."""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])

# cli → server → generator / grader → key → families → algebra → common (docs/ARCHITECTURE.md)
BELOW = {
    "common": set(),
    "algebra": {"common"},
    "families": {"algebra", "common"},
    "key": {"families", "algebra", "common"},
    "generator": {"key", "families", "algebra", "common"},
    "grader": {"key", "families", "algebra", "common"},
    "server": {"generator", "grader", "key", "families", "algebra", "common"},
    "cli": {"server", "generator", "grader", "key", "families", "algebra", "common"},
}
ROOMS = set(BELOW)

# The drawing code lays out a solution's figure (families/scene.h) and prints it; it never
# goes back to the families or the algebra for a parameter or an exact value.
DRAWING = {"generator/diagram.cpp", "generator/diagram.h", "generator/canvas.cpp", "generator/canvas.h",
           "generator/view.cpp", "generator/view.h", "generator/drawing.h", "generator/tikz_printer.cpp",
           "generator/tikz_printer.h", "generator/svg_printer.cpp", "generator/svg_printer.h"}
DRAWING_MAY_INCLUDE = {"families/scene.h", "families/solution.h"}
QUOTED = re.compile(r'^\s*#\s*include\s*"([^"]+)"')

INCLUDE = re.compile(r'^\s*#\s*include\s*"([a-z_]+)/')
LINK = re.compile(r"hamilton::([a-z_]+)")
BARE_THROW = re.compile(r"\bthrow\s+std::")
FOREIGN_BASE = re.compile(r"(class|struct)\s+\w+\s*(final\s*)?:\s*(public\s+)?std::(\w+_)?(exception|error|argument|range)\b")


MAX_FUNCTION_LINES = 80
FUNCTION_HEAD = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(mutable)?\s*(->\s*[\w:<>,\s\*&]+)?$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try|namespace|class|struct|enum|union)\b")


def closing(s, i):
    """The index of the brace that closes s[i] == '{', strings, characters and comments skipped."""
    depth, j = 0, i
    while j < len(s):
        c = s[j]
        if c in "\"'":
            raw = c == '"' and s[j - 1] == "R" and s[j + 1] == "("
            if raw:
                j = s.index(')"', j) + 2
                continue
            j += 1
            while s[j] != c:
                j += 2 if s[j] == "\\" else 1
        elif s.startswith("//", j):
            j = s.index("\n", j)
            continue
        elif s.startswith("/*", j):
            j = s.index("*/", j) + 2
            continue
        elif c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0:
                return j
        j += 1
    return len(s) - 1


def long_functions(text):
    """(line, length) of every function or lambda body longer than MAX_FUNCTION_LINES."""
    out, i = [], 0
    while (j := text.find("{", i)) >= 0:
        before = text[max(0, j - 300):j].rstrip()
        if FUNCTION_HEAD.search(before):
            head = before[max(before.rfind(";"), before.rfind("{"), before.rfind("}")) + 1:].split("(")[0].split()
            if head and not CONTROL.search(head[-1]):
                k = closing(text, j)
                n = text.count("\n", j, k) + 1
                if n > MAX_FUNCTION_LINES:
                    out.append((text.count("\n", 0, j) + 1, n))
        i = j + 1
    return out


def sources(room):
    d = ROOT / room
    return sorted(p for p in d.rglob("*") if p.suffix in (".h", ".cpp"))  # a room's subfolders too (families/expression)


def main():
    breaches = []
    checked = 0
    for room, allowed in BELOW.items():
        for path in sources(room):
            checked += 1
            rel = path.relative_to(ROOT)
            for line, n in long_functions(path.read_text(encoding="utf-8")):
                breaches.append(f"{rel}:{line}: a function of {n} lines; split it (at most {MAX_FUNCTION_LINES})")
            for n, text in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(text)
                if m and m.group(1) in ROOMS and m.group(1) != room and m.group(1) not in allowed:
                    breaches.append(f"{rel}:{n}: {room} includes {m.group(1)}, which is not below it")
                q = QUOTED.match(text)
                if (q and rel.as_posix() in DRAWING and q.group(1).split("/")[0] in ("algebra", "families")
                        and q.group(1) not in DRAWING_MAY_INCLUDE):
                    breaches.append(f"{rel}:{n}: the drawing code includes {q.group(1)}; it lays out the solution's figure only")
                code = text.split("//", 1)[0]
                if BARE_THROW.search(code):
                    breaches.append(f"{rel}:{n}: a bare std:: throw; throw a hamilton::Error (common/error.h)")
                if FOREIGN_BASE.search(code) and rel.as_posix() != "common/error.h":
                    breaches.append(f"{rel}:{n}: an exception outside the hamilton::Error tree")
        cmake = (ROOT / room / "CMakeLists.txt").read_text(encoding="utf-8")
        for target in set(LINK.findall(cmake)) - {room}:
            if target not in allowed:
                breaches.append(f"{room}/CMakeLists.txt: {room} links hamilton::{target}, which is not below it")
        if "${PROJECT_SOURCE_DIR})" in cmake and "target_include_directories" in cmake:
            for line in cmake.splitlines():
                if "target_include_directories" in line and "${PROJECT_SOURCE_DIR}" in line:
                    breaches.append(f"{room}/CMakeLists.txt: the whole source tree as an include folder")
    for path in sorted(DRAWING):
        if not (ROOT / path).is_file():
            breaches.append(f"{path}: listed as drawing code but not there; keep DRAWING up to date")
    for b in breaches:
        print(b)
    if checked < 100:
        print(f"only {checked} source files found under {ROOT}: the wrong folder?")
        return 1
    print(f"{checked} files of {len(BELOW)} rooms: {len(breaches)} breaches")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
