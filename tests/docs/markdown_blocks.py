"""The code block after a marker line of a Markdown file (the README's quick-starts, which
tests/docs checks against the example files they must equal)."""


def code_block(path, marker):
    """The text of the first fenced code block after the line `marker` in the file at path
    (with a final newline), or None when the file has no such block."""
    lines, inside, found = [], False, False
    for line in open(path, encoding="utf-8").read().split("\n"):
        if line == marker:
            found = True
        elif found and line.startswith("```"):
            if inside:
                return "\n".join(lines) + "\n"
            inside = True
        elif found and inside:
            lines.append(line)
    return None
