"""The README's walkthrough ("Write your own scenario") as a user follows it.

Why: the walkthrough prints what `hfdea validate` shows for the file built
from its YAML blocks 1-4; when a key is added to the table, that printout goes
stale unnoticed (it did: material.dielectric_relaxation).  This test builds the
file from the README's own blocks, runs the real command and compares its
output with the README's block line by line, and checks the two typos of the
same section are reported as printed.

Usage: readme_walkthrough.py WORKDIR HFDEA README
"""
import os
import subprocess
import sys


def section(text):
    start = text.index("## Write your own scenario")
    return text[start:text.index("\n## ", start + 1)]


def blocks(text, lang):
    """The fenced blocks of language lang ("" for a bare fence), in order."""
    out, current, inside = [], None, False
    for line in text.splitlines(keepends=True):
        if line.startswith("```"):
            if inside:
                if current is not None:
                    out.append("".join(current))
                current, inside = None, False
            else:
                inside = True
                current = [] if line.strip() == "```" + lang else None
        elif inside and current is not None:
            current.append(line)
    return out


def main():
    work, hfdea, readme = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    walk = section(open(readme, encoding="utf-8").read())
    yaml = blocks(walk, "yaml")
    plain = blocks(walk, "")
    scenario = os.path.join(work, "my-fiber.yaml")
    with open(scenario, "w", encoding="utf-8") as f:
        f.write("".join(yaml[:4]))
    got = subprocess.run([hfdea, "validate", scenario], capture_output=True, text=True)
    expected = next(b for b in plain if b.startswith("# resolved scenario"))
    failures = []
    if got.returncode != 0:
        failures.append("validate exit %d: %s" % (got.returncode, got.stderr))
    if got.stdout != expected:
        exp, out = expected.splitlines(), got.stdout.splitlines()
        for i in range(max(len(exp), len(out))):
            e = exp[i] if i < len(exp) else "<none>"
            o = out[i] if i < len(out) else "<none>"
            if e != o:
                failures.append("validate line %d: README %r, hfdea %r" % (i + 1, e, o))
                break
    # the two typos the README shows, on the same file
    typo = os.path.join(work, "my-fiber.yaml")
    text = "".join(yaml[:4]).replace("length: 10 mm ", "length: 10 mg ", 1)
    text = text.replace("[10 %, 90 %]", "[10 %, 90]", 1)
    with open(typo, "w", encoding="utf-8") as f:
        f.write(text)
    bad = subprocess.run([hfdea, "validate", typo], capture_output=True, text=True)
    shown = next(b for b in plain if "2 errors" in b)
    if bad.returncode != 2:
        failures.append("typos: exit %d, expected 2" % bad.returncode)
    if bad.stderr.replace(typo, "my-fiber.yaml") != shown:
        failures.append("typos: hfdea printed %r, the README %r" % (bad.stderr, shown))
    for f in failures:
        print("FAIL:", f)
    print("checked the walkthrough's validate output (%d lines) and its two typos"
          % len(expected.splitlines()))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
