#!/usr/bin/python3
"""Runs the Python quick start of README.md (the ```python block after the line
"<!-- python-quickstart -->"), so the snippet the README shows cannot drift from the module.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        examples/python/readme_quickstart.py README.md
"""
import sys

MARKER = "<!-- python-quickstart -->"


def snippet(readme):
    text = open(readme, encoding="utf-8").read()
    assert MARKER in text, f"{readme}: no '{MARKER}' line"
    after = text.split(MARKER, 1)[1]
    assert "```python\n" in after, f"{readme}: no ```python block after {MARKER}"
    code = after.split("```python\n", 1)[1]
    assert "\n```" in code, f"{readme}: the ```python block after {MARKER} is not closed"
    return code.split("\n```", 1)[0] + "\n"


def main():
    code = snippet(sys.argv[1])
    lines = code.count("\n")
    assert 0 < lines <= 15, f"the quick start is {lines} lines; keep it short"
    exec(compile(code, "README.md (python quick start)", "exec"), {"__name__": "__readme__"})
    print(f"README python quick start: {lines} lines ran")
    return 0


if __name__ == "__main__":
    sys.exit(main())
