#!/usr/bin/python3
"""make check-docs: no comment or document names a file, README section or method section
that is not in the repository.

Reads every document (*.md) whole and the comments of every other source file (C++ `//` and
`/* */`, `#` in Python, shell, CMake, TOML and the Makefile, `<!-- -->` in MJCF, and Python
docstrings), and checks three kinds of reference:

- a path (`src/io/trace.h`, `plant/plant.h`, `../models/coupled_vdp.xml`, `tools/figures.py`): some
  file or folder of the tree has it as its path or as the tail of its path, or it resolves
  from the citing file's folder; a bare file name with a source suffix (`gains.cc`) names
  some file of the tree. Only paths that start at a folder of the tree are references to
  it (`figures/captions.json`, `RESULTS/bench.md` are what a run writes); a name given
  to text that is not a file (`parsed as scenarios/fuzz.toml`) or an example message
  (`"scenarios/x.toml:12: …"`) is not one either;
- a README section (`README, "How it is built"`, and `see "Sweeps"` inside the README): a
  heading of README.md;
- a method section (`method §8.2`, `§3–4`): a numbered heading of docs/method.md;
- a document by name (an all-caps design document): a file of the tree.

Paths with placeholders (`<name>`, `NAME`, `*`, `{…}`, `$VAR`), absolute ones and what
runs write (results/, build*/, a scratch folder) are not references to the tree.
Usage: tools/check_docs_refs.py [SOURCE_DIR]   (default: this file's repository)
Exits 1 naming file and line of each broken reference, 0 when there is none.
"""
import os
import re
import sys

SKIP_DIRS = {".git", "results", "__pycache__"}
SOURCE_SUFFIXES = (".h", ".cc", ".py", ".sh")  # bare names of these are checked
PATH_SUFFIXES = SOURCE_SUFFIXES + (".md", ".toml", ".xml", ".txt", ".supp", ".json")
# Where a run or a test writes: not files of the tree.
OUTPUT_ROOTS = ("results", "work", "tmp", "runs", "usr", "bin", "share")
HASH_COMMENTS = (".py", ".sh", ".toml", ".txt", ".supp", ".cmake")

PATH_RE = re.compile(r"(?<![\w./<>{}$*-])((?:\.\.?/)*[A-Za-z0-9_][\w.-]*(?:/[\w.-]+)*"
                     r"(?:/|\.(?:" + "|".join(s[1:] for s in PATH_SUFFIXES) + r")\b))")
README_SECTION_RE = re.compile(r"README(?:\.md)?(?:'s)?,?\s+(?:section\s+)?\"([^\"]+)\"")
SEE_SECTION_RE = re.compile(r"\bsee \"([^\"]+)\"")
# Documents cited by name: each must be a file of the tree (<NAME>.md).
DOC_NAME_RE = re.compile(r"\b(SPEC|ARCHITECTURE|CHANGELOG|CONTRIBUTING|HACKING)(?:\.md)?\b")
METHOD_RE = re.compile(r"(?:(paper|SPEC)\s+)?§\s?(\d+(?:\.\d+)?)(?:\s?[–-]\s?(\d+))?")


def tree(root):
    """Every file and folder of the tree, as paths relative to root."""
    files, dirs = set(), set()
    for d, subdirs, names in os.walk(root):
        subdirs[:] = [s for s in subdirs if s not in SKIP_DIRS and not s.startswith("build")]
        rel = os.path.relpath(d, root)
        if rel != ".":
            dirs.add(rel)
        for n in names:
            files.add(os.path.normpath(os.path.join(rel, n)))
    return files, dirs


def comments(path, text):
    """(line number, text) of the parts of `text` that are prose: the whole of a document,
    the comments of code."""
    name = os.path.basename(path)
    if path.endswith(".md"):
        return list(enumerate(text.split("\n"), 1))
    out = []

    def add(start, chunk):
        line = text.count("\n", 0, start) + 1
        for i, part in enumerate(chunk.split("\n")):
            out.append((line + i, part))

    if path.endswith((".h", ".cc")):
        # Comments outside string literals.
        for m in re.finditer(r'"(?:\\.|[^"\\\n])*"|//[^\n]*|/\*.*?\*/', text, re.S):
            if not m.group(0).startswith('"'):
                add(m.start(), m.group(0))
    elif path.endswith(".xml"):
        for m in re.finditer(r"<!--.*?-->", text, re.S):
            add(m.start(), m.group(0))
    elif path.endswith(HASH_COMMENTS) or name in ("Makefile", "CMakeLists.txt", "run") \
            or "." not in name:
        for m in re.finditer(r"(?m)(?:^|\s)(#[^\n]*)", text):
            if not m.group(1).startswith("#!"):
                add(m.start(1), m.group(1))
        if path.endswith(".py"):
            for m in re.finditer(r'"""(.*?)"""', text, re.S):
                add(m.start(1), m.group(1))
    return out


def joined(lines):
    """Comment lines joined into one text (comment markers dropped), with the line number of
    each character, so a reference broken over two lines is still one."""
    text, where = "", []
    for number, line in lines:
        line = re.sub(r"^\s*(?:(?://+|/?\*+|#+|<!--)\s*)?", "", line)
        text += line + " "
        where += [number] * (len(line) + 1)
    return text, where


def readme_sections(root):
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        return {re.sub(r"[`*]", "", m.group(1)).strip()
                for m in re.finditer(r"(?m)^#+\s+(.*)$", f.read())}


def method_sections(root):
    with open(os.path.join(root, "docs", "method.md"), encoding="utf-8") as f:
        return set(re.findall(r"(?m)^#+\s+(\d+(?:\.\d+)?)\.?\s", f.read()))


def path_exists(token, citing, files, dirs):
    token = token.rstrip("/.")
    if not token or token.startswith("/"):
        return True
    if "/" not in token:
        if not token.endswith(SOURCE_SUFFIXES):
            return True  # bench.md, x.toml: outputs and scratch names, not checked
        return any(os.path.basename(f) == token for f in files)
    parts = [p for p in token.split("/") if p not in ("", ".", "..")]
    if parts[0] in OUTPUT_ROOTS or parts[0].startswith(("build", "BM_")):
        return True
    if any(re.fullmatch(r"[A-Z][A-Z0-9_]*", p) or "NAME" in p for p in parts):
        return True  # a placeholder: RESULTS/bench.md, models/NAME.xml
    if not token.startswith(".") and parts[0] not in {os.path.basename(d) for d in dirs}:
        return True  # starts at no folder of the tree: an output (figures/captions.json)
    local = os.path.normpath(os.path.join(os.path.dirname(citing), token))
    if local in files or local in dirs:
        return True
    tail = os.path.normpath(token).lstrip("./")
    return any(p == tail or p.endswith("/" + tail) for p in files | dirs)


def check(root):
    files, dirs = tree(root)
    sections = readme_sections(root)
    method = method_sections(root)
    problems = []
    for rel in sorted(files):
        if not (rel.endswith(PATH_SUFFIXES + (".cmake",)) or os.path.basename(rel) in
                ("Makefile", "CMakeLists.txt") or rel == os.path.join(".ci", "run")):
            continue
        if rel.startswith(os.path.join("tests", "fuzz", "corpus")):
            continue  # fuzzer inputs: copies of scenarios, comments and all
        try:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                text = f.read()
        except (UnicodeDecodeError, OSError):
            continue
        prose, where = joined(comments(rel, text))

        def report(m, what):
            problems.append(f"{rel}:{where[min(m.start(), len(where) - 1)]}: {what}")

        for m in PATH_RE.finditer(prose):
            token = m.group(1)
            after = prose[m.end():m.end() + 1]
            if after and after in "<*{$":
                continue  # a placeholder follows: models/<name>.xml, sweeps/*.toml
            if re.match(r":\d", prose[m.end():m.end() + 2]) or \
                    re.search(r"\bas\s+`?$", prose[max(0, m.start() - 12):m.start()]):
                continue  # an example message "x.toml:12: …"; text "parsed as x.toml"
            if not path_exists(token, rel, files, dirs):
                report(m, f"names {token}, which is not in the repository")
        for rx in (README_SECTION_RE,) + ((SEE_SECTION_RE,) if rel == "README.md" else ()):
            for m in rx.finditer(prose):
                if not any(s == m.group(1) or s.startswith(m.group(1) + " (")
                           for s in sections):
                    report(m, f'names the README section "{m.group(1)}", which it does not '
                              f"have (sections: {', '.join(sorted(sections))})")
        for m in DOC_NAME_RE.finditer(prose):
            if rel == os.path.join("tools", "check_docs_refs.py"):
                break  # this file lists the names it looks for
            if not any(os.path.basename(f).startswith(m.group(1) + ".") for f in files):
                report(m, f"cites {m.group(1)}, which is not in the repository")
        for m in METHOD_RE.finditer(prose):
            if m.group(1):
                continue  # another document's sections (the paper's; SPEC is reported)
            first = m.group(2)
            names = [first]
            if m.group(3):
                names.append(m.group(3))
            for n in names:
                if n not in method:
                    report(m, f"names §{n}, which docs/method.md does not have")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    root = os.path.abspath(root)
    problems = check(root)
    for p in problems:
        print(f"check_docs_refs: {p}", file=sys.stderr)
    if problems:
        print(f"check_docs_refs: {len(problems)} broken reference(s)", file=sys.stderr)
        return 1
    print("check_docs_refs: every file, README section and method section named exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
