#!/usr/bin/python3
"""tools/check_docs_refs.py: the tree has no broken reference, and each kind is caught.

  /usr/bin/python3 tests/tools/test_docs_refs.py

Checks: the repository passes; a made-up tree whose comments and documents name a missing
file (by path, by tail, by bare name), a missing README section, a missing method section
and a document that is not there fails with exit 1 naming file, line and reference, while
its valid references (and outputs, placeholders) pass.  Exits 1 on any failure.
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TOOL = os.path.join(ROOT, "tools", "check_docs_refs.py")

FILES = {
    "README.md": "# x\n\n## How it is built\n\nSee \"How it is built\" and see \"Gone\".\n"
                 "`src/a/b.h`, `results/bench.md`, `models/<name>.xml`, method §2.\n",
    "docs/method.md": "# method\n\n## 1. One\n\n## 2. Two\n\n### 2.1 Sub\n\nAs SPEC §3 says.\n",
    "src/a/b.h": "// See README, \"How it is built\", and a/b.h, b.h, method §2.1.\n"
                 "// Also README, \"Structure\" and method §9 and src/a/missing.h.\n",
    "src/a/c.cc": "#include \"a/b.h\"\n// gone.cc and scripts/gone.sh are not here;\n"
                  "const char* p = \"tools/none.py\";  // a string is code, not prose\n",
    "tools/t.py": "#!/usr/bin/python3\n\"\"\"Reads RESULTS_DIR/summary.json, figures/captions.json,\n"
                  "src/a/b.h and tools/none.py.\"\"\"\n",
}
EXPECTED_BROKEN = [
    'README.md:5: names the README section "Gone"',
    "docs/method.md:9: cites SPEC",
    'src/a/b.h:2: names the README section "Structure"',
    "src/a/b.h:2: names §9",
    "src/a/b.h:2: names src/a/missing.h",
    "src/a/c.cc:2: names gone.cc",
    "src/a/c.cc:2: names scripts/gone.sh",
    "tools/t.py:3: names tools/none.py",
]


def run(root):
    return subprocess.run(["/usr/bin/python3", TOOL, root], capture_output=True, text=True)


def main():
    failures = []
    r = run(ROOT)
    if r.returncode != 0:
        failures.append(f"the repository has broken references:\n{r.stderr}")
    with tempfile.TemporaryDirectory() as tmp:
        for rel, text in FILES.items():
            os.makedirs(os.path.join(tmp, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(tmp, rel), "w", encoding="utf-8") as f:
                f.write(text)
        os.makedirs(os.path.join(tmp, "scripts"))
        r = run(tmp)
        if r.returncode != 1:
            failures.append(f"made-up tree: exit {r.returncode}, expected 1")
        lines = [ln.removeprefix("check_docs_refs: ") for ln in r.stderr.splitlines()]
        for want in EXPECTED_BROKEN:
            if not any(ln.startswith(want) for ln in lines):
                failures.append(f"not reported: {want}")
        reported = [ln for ln in lines if not ln.endswith("broken reference(s)")]
        for ln in reported:
            if not any(ln.startswith(w) for w in EXPECTED_BROKEN):
                failures.append(f"reported but valid: {ln}")
    for f in failures:
        print(f"test_docs_refs: FAIL: {f}", file=sys.stderr)
    if not failures:
        print("test_docs_refs: ok")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
