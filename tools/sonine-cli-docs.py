#!/usr/bin/env python3
"""The option tables of docs/cli.md, generated from the library's parameter table
(lib/core/params.c) and sonine-converge's --help by the tool itself (its hidden option
--help-markdown): everything between the two markers

    <!-- generated: sonine-converge --help-markdown ... -->
    <!-- end generated: sonine-converge --help-markdown -->

is the tool's output; the rest of docs/cli.md is written by hand.

    tools/sonine-cli-docs.py --write [--tool build/tools/sonine-converge] [--doc docs/cli.md]
    tools/sonine-cli-docs.py --check ...

--write replaces the generated part; --check (the test tool_converge_cli_docs_current) exits 1
with a diff when it is out of date.  Exit 2: the tool does not run or the markers are
missing.
"""
import argparse
import difflib
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = ("<!-- generated: sonine-converge --help-markdown (the parameter table of "
         "lib/core/params.c and the tool's --help); do not edit by hand: "
         "python3 tools/sonine-cli-docs.py --write -->")
END = "<!-- end generated: sonine-converge --help-markdown -->"
BLOCK = re.compile(r"<!-- generated: sonine-converge --help-markdown[^\n]*-->\n.*?\n" +
                   re.escape(END), re.S)


def generated(tool):
    """The generated part, markers included, from the tool's --help-markdown."""
    try:
        out = subprocess.run([tool, "--help-markdown"], capture_output=True, text=True,
                             timeout=60)
    except OSError as e:
        print("sonine-cli-docs: cannot run %s: %s (build it: cmake --build build)" % (tool, e),
              file=sys.stderr)
        sys.exit(2)
    if out.returncode != 0:
        print("sonine-cli-docs: %s --help-markdown exited %d: %s"
              % (tool, out.returncode, out.stderr.strip()), file=sys.stderr)
        sys.exit(2)
    return "%s\n%s\n%s" % (BEGIN, out.stdout.strip("\n"), END)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tool", default=os.path.join(ROOT, "build", "tools", "sonine-converge"),
                    help="the built sonine-converge (default: build/tools/sonine-converge)")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "cli.md"),
                    help="the user guide (default: docs/cli.md)")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="replace the generated part")
    mode.add_argument("--check", action="store_true",
                      help="exit 1 with a diff when the generated part is out of date")
    a = ap.parse_args()

    with open(a.doc, encoding="utf-8") as f:
        text = f.read()
    blocks = BLOCK.findall(text)
    if len(blocks) != 1:
        print("sonine-cli-docs: %s has %d generated parts (want exactly one between %r and %r)"
              % (a.doc, len(blocks), BEGIN[:45] + "...", END), file=sys.stderr)
        sys.exit(2)
    want = generated(a.tool)
    if blocks[0] == want:
        print("%s: the generated option tables are up to date" % a.doc)
        return 0
    if a.write:
        with open(a.doc, "w", encoding="utf-8") as f:
            f.write(text.replace(blocks[0], want))
        print("%s: option tables regenerated from %s --help-markdown" % (a.doc, a.tool))
        return 0
    sys.stdout.writelines(difflib.unified_diff(
        blocks[0].splitlines(True), want.splitlines(True), a.doc + " (now)",
        a.tool + " --help-markdown"))
    print("\nFAIL: the option tables of %s are out of date with the parameter table "
          "(lib/core/params.c) and the tool's --help.  Regenerate them with:\n"
          "  python3 tools/sonine-cli-docs.py --tool %s --doc %s --write"
          % (a.doc, a.tool, a.doc))
    return 1


if __name__ == "__main__":
    sys.exit(main())
